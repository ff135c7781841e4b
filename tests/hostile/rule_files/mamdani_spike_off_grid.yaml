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
    defuzzifier: {method: centroid}
    terms: {t: {shape: triangle, a: 0.001, b: 0.001, c: 0.001}}
rules:
  - {if: {x: always}, then: {y: t}}
