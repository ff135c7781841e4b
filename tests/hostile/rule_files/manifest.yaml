# The hostile rule-file corpus (tests/test_hostile_rule_files.py): each case is run through the
# installed CLI under a 1 GiB address-space limit and a timeout; it must exit 1 with a message
# that names the file and a line ("expect" is a fragment of it, "line" the line it must name),
# print no traceback and change no file. "args" follow the file (eval's --set values).
# "generated" cases are written by the test (too large to keep in the repository).
- {file: alias_bomb.yaml, command: validate, line: 7, expect: "more than 200,000 values (counting what aliases repeat)"}
- {file: recursive_alias.yaml, command: validate, line: 2, expect: "the alias *loop stands inside the node it names"}
- {file: recursive_merge.yaml, command: validate, line: 4, expect: "the alias *d stands inside the node it names"}
- {file: tag_custom.yaml, command: validate, line: 2, expect: "YAML tag '!custom': tags are not part of the language"}
- {file: tag_python.yaml, command: validate, line: 2, expect: "python/name:os.system': tags are not part of the language"}
- {file: deep_yaml.yaml, command: validate, line: 2, expect: "nested more than 64 levels deep"}
- {file: bad_date.yaml, command: validate, line: 2, expect: "cannot read the value '2024-13-45'"}
- {file: huge_int.yaml, command: validate, line: 7, expect: "cannot read the value"}
- {file: nul_byte.yaml, command: validate, line: 2, expect: "character U+0000 is not allowed"}
- {file: non_utf8.yaml, command: validate, line: 3, expect: "not UTF-8 text: byte 0xe9"}
- {file: parens_300.yaml, command: validate, line: 15, expect: "nested more than 100 levels deep"}
- {file: sum_1000.yaml, command: validate, line: 15, expect: "a sum of n terms counts n − 1"}
- {file: unary_10000.yaml, command: validate, line: 15, expect: "nested more than 100 levels deep"}
- {file: condition_parens_200.yaml, command: validate, line: 14, expect: "brackets nested more than 100 deep"}
- {file: constant_1e999.yaml, command: validate, line: 15, expect: "y: input should be a finite number (got inf)"}
- {file: expression_1e999.yaml, command: validate, line: 15, expect: "the number 1e999 at position 5 is too large"}
- {file: wrap_period_zero.yaml, command: validate, line: 15, expect: "'wrap(1, 0)' is not a finite number"}
- {file: term_span_overflow.yaml, command: validate, line: 9, expect: "span more than a double can hold"}
- {file: period_too_small.yaml, command: validate, line: 8, expect: "too small to turn into an angle"}
- {file: mamdani_range_1e308.yaml, command: validate, line: 11, expect: "wider than a double can hold"}
- {file: mamdani_range_1e306.yaml, command: validate, line: 11, expect: "too wide to defuzzify in doubles"}
- {file: exact_overlap_9.yaml, command: validate, line: 12, expect: "the exact centroid allows at most 8"}
- {file: circular_inf.yaml, command: eval, args: [--set, x=inf], line: null, expect: "a circular input needs a finite angle"}
- {file: wrap_runtime_zero.yaml, command: eval, args: [--set, x=0.5, --set, p=0], line: 18, expect: "fires and gives 'y' = nan (not a finite number)"}
- {file: wrap_runtime_zero.yaml, command: eval, args: [--set, x=0.5, --set, p=0, --explain], line: 18, expect: "fires and gives 'y' = nan"}
- {file: mamdani_spike_off_grid.yaml, command: eval, args: [--set, x=0.5], line: null, expect: "zero at every sampled point"}
- {file: too_big.yaml, generated: too_big, command: validate, line: generated, expect: "goes on past 2,097,152 bytes"}
- {file: too_many_values.yaml, generated: too_many_values, command: validate, line: generated, expect: "more than 200,000 values"}
- {file: too_many_terms.yaml, generated: too_many_terms, command: validate, line: generated, expect: "terms: more than 100 entries, the most allowed"}
- {file: too_many_rules.yaml, generated: too_many_rules, command: validate, line: generated, expect: "50,000 rules, the most a file may hold"}
