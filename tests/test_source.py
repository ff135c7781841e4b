"""The YAML reader keeps every position, refuses duplicate keys and reads 1.2 booleans."""

import pytest

from fuzzyspec import SpecError
from fuzzyspec.source import parse_document, read_document

TEXT = """\
top:
  child: [10, 20]
  other:
    deep: x
list:
  - {a: 1}
  - {a: 2}
"""


def test_positions_of_values_and_keys():
    doc = parse_document(TEXT, "f.yaml")
    assert str(doc.location(("top", "child", 1))) == "f.yaml:2:15"
    assert str(doc.location(("top", "other", "deep"))) == "f.yaml:4:11"
    assert str(doc.location(("top", "other", "deep"), key=True)) == "f.yaml:4:5"
    assert str(doc.location(("list", 1, "a"))) == "f.yaml:7:9"


def test_unknown_paths_fall_back_to_the_nearest_parent():
    doc = parse_document(TEXT, "f.yaml")
    assert str(doc.location(("top", "other", "nope", 3))) == "f.yaml:4:5"
    assert str(doc.location(())) == "f.yaml:1:1"


def test_duplicate_keys_are_refused_with_both_lines():
    with pytest.raises(SpecError, match=r"f.yaml:3:1: duplicate key 'a' \(first given on line 1\)"):
        parse_document("a: 1\nb: 2\na: 3\n", "f.yaml")


def test_merge_keys_and_explicit_keys_win():
    doc = parse_document("base: &b {x: 1, y: 2}\nitem:\n  <<: *b\n  y: 5\n")
    assert doc.data["item"] == {"x": 1, "y": 5}


def test_booleans_are_yaml_1_2():
    doc = parse_document("a: on\nb: no\nc: true\nd: False\n")
    assert doc.data == {"a": "on", "b": "no", "c": True, "d": False}


def test_syntax_error_and_empty_file():
    with pytest.raises(SpecError, match=r"^f.yaml:2:\d+: YAML syntax error"):
        parse_document("a: 1\n b: 2\n", "f.yaml")
    with pytest.raises(SpecError, match="the file is empty"):
        parse_document("# only a comment\n", "f.yaml")


def test_unreadable_files(tmp_path):
    with pytest.raises(SpecError, match="is a directory"):
        read_document(tmp_path)
    binary = tmp_path / "b.yaml"
    binary.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(SpecError, match="not UTF-8"):
        read_document(binary)
