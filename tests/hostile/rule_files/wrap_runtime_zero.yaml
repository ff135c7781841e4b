schema_version: 1
name: hostile
type: takagi_sugeno
on_no_rule_fired: {action: default, value: 0}
inputs:
  x:
    range: {min: -1, max: 1}
    terms:
      neg: {shape: triangle, a: -2, b: -1, c: 0}
      pos: {shape: triangle, a: 0, b: 1, c: 2}
  p:
    range: {min: -1, max: 1}
    terms: {all: {shape: constant, level: 1}}
outputs:
  y: {range: {min: -10, max: 10}}
rules:
  - {if: {x: neg, p: all}, then: {y: -5}}
  - {if: {x: pos, p: all}, then: {y: 'wrap(x, p)'}}
