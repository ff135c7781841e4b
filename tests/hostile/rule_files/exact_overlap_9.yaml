schema_version: 1
name: hostile
type: mamdani
on_no_rule_fired: {action: default, value: 0}
inputs:
  x:
    range: {min: 0, max: 1}
    terms: {always: {shape: constant, level: 1}}
outputs:
  y:
    range: {min: -10, max: 10}
    defuzzifier: {method: centroid, exact: true}
    terms: {t0: {shape: triangle, a: -10, b: -5.00, c: 10}, t1: {shape: triangle, a: -10, b: -4.99, c: 10}, t2: {shape: triangle, a: -10, b: -4.98, c: 10}, t3: {shape: triangle, a: -10, b: -4.97, c: 10}, t4: {shape: triangle, a: -10, b: -4.96, c: 10}, t5: {shape: triangle, a: -10, b: -4.95, c: 10}, t6: {shape: triangle, a: -10, b: -4.94, c: 10}, t7: {shape: triangle, a: -10, b: -4.93, c: 10}, t8: {shape: triangle, a: -10, b: -4.92, c: 10}}
rules:
  - {if: {x: always}, then: {y: t0}}
