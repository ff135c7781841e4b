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
    range: {min: -1.0e+308, max: 1.0e+308}
    defuzzifier: {method: centroid}
    terms: {t: {shape: triangle, a: -1, b: 0, c: 1}}
rules:
  - {if: {x: always}, then: {y: t}}
