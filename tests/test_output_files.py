"""The one rule for every file the tools write (fuzzyspec/output_files.py)."""

from __future__ import annotations

import os

import pytest

from fuzzyspec.output_files import OutputError, OutputFolder, write_text


def test_new_file_is_written(tmp_path):
    target = write_text(tmp_path / "a.txt", "hello")
    assert target.read_text() == "hello"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]  # no temporary left behind


def test_existing_file_is_kept_without_force(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("the user's")
    with pytest.raises(OutputError, match="exists; not overwriting"):
        write_text(target, "ours")
    assert target.read_text() == "the user's"


def test_force_replaces(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")
    write_text(target, "new", force=True)
    assert target.read_text() == "new"


def test_symlink_is_never_followed_even_with_force(tmp_path):
    outside = tmp_path / "outside.txt"
    outside.write_text("precious")
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "a.txt").symlink_to(outside)
    for force in (False, True):
        with pytest.raises(OutputError, match="symbolic link"):
            write_text(folder / "a.txt", "ours", force=force)
    assert outside.read_text() == "precious"
    assert (folder / "a.txt").is_symlink()


def test_dangling_symlink_does_not_create_its_target(tmp_path):
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "a.txt").symlink_to(tmp_path / "elsewhere.txt")
    with pytest.raises(OutputError):
        write_text(folder / "a.txt", "ours")
    assert not (tmp_path / "elsewhere.txt").exists()


def test_force_onto_a_hard_link_of_the_input_is_refused(tmp_path):
    source = tmp_path / "in.yaml"
    source.write_text("input")
    os.link(source, tmp_path / "out.yaml")
    with pytest.raises(OutputError, match="is the input file"):
        write_text(tmp_path / "out.yaml", "ours", force=True, inputs=[source])
    assert source.read_text() == "input"


def test_missing_parent_is_one_line(tmp_path):
    with pytest.raises(OutputError, match="does not exist") as info:
        write_text(tmp_path / "no" / "such" / "a.txt", "x")
    assert "\n" not in str(info.value)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_unwritable_folder_is_one_line(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        with pytest.raises(OutputError, match="cannot write"):
            write_text(folder / "a.txt", "x")
    finally:
        folder.chmod(0o700)


def test_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "fig.png"
    target.write_text("old picture")

    class Broken:
        def savefig(self, handle, **_):
            handle.write(b"half")
            raise OSError(28, "No space left on device")

    from fuzzyspec.output_files import save_figure

    with pytest.raises(OutputError, match="No space left"):
        save_figure(Broken(), target, force=True)
    assert target.read_text() == "old picture"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]


def test_folder_checks_every_name_before_writing(tmp_path):
    out = OutputFolder(tmp_path / "run")
    out.root.mkdir()
    (out.root / "metrics.json").write_text("the user's")
    with pytest.raises(OutputError, match="metrics.json"):
        out.check(["trajectory.csv", "metrics.json"])
    assert sorted(p.name for p in out.root.iterdir()) == ["metrics.json"]


def test_folder_refuses_names_that_climb_out_or_pass_a_symlinked_subfolder(tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = OutputFolder(tmp_path / "run")
    out.root.mkdir()
    (out.root / "sub").symlink_to(elsewhere)
    with pytest.raises(OutputError, match="inside"):
        out.write_text("../x.txt", "x")
    with pytest.raises(OutputError, match="symbolic link"):
        out.write_text("sub/x.txt", "x")
    assert list(elsewhere.iterdir()) == []
    assert not (tmp_path / "x.txt").exists()


def test_written_file_has_the_permissions_open_would_give(tmp_path):
    mask = os.umask(0o022)
    try:
        target = write_text(tmp_path / "a.txt", "x")
    finally:
        os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o644  # not the temporary file's private 0600


def test_force_keeps_the_permissions_of_the_file_it_replaces(tmp_path):
    target = tmp_path / "a.sh"
    target.write_text("old")
    target.chmod(0o750)
    write_text(target, "new", force=True)
    assert target.stat().st_mode & 0o777 == 0o750


def test_force_never_replaces_what_is_not_a_regular_file(tmp_path):
    pipe = tmp_path / "pipe.png"
    os.mkfifo(pipe)
    with pytest.raises(OutputError, match="not a regular file"):
        write_text(pipe, "x", force=True)
    assert pipe.is_fifo()


def test_write_with_gives_a_temporary_name_with_the_suffix_and_renames_it(tmp_path):
    seen = []

    def produce(temporary):
        seen.append(temporary)
        temporary.write_bytes(b"GIF89a")

    target = OutputFolder(tmp_path).write_with("run.gif", produce)
    assert seen[0].parent == tmp_path and seen[0].suffix == ".gif" and seen[0] != target
    assert target.read_bytes() == b"GIF89a"
    assert [p.name for p in tmp_path.iterdir()] == ["run.gif"]


def test_folder_check_finds_a_symlinked_subfolder_before_anything_is_written(tmp_path):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = OutputFolder(tmp_path / "run")
    out.root.mkdir()
    (out.root / "nav-a").symlink_to(elsewhere)
    with pytest.raises(OutputError, match="nav-a: is a symbolic link"):
        out.check(["report.md", "nav-a/metrics.json"])
    with pytest.raises(OutputError, match="symbolic link"):
        out.sub("nav-a")
    assert list(out.root.iterdir()) == [out.root / "nav-a"]


def test_folder_that_is_a_file_or_a_dangling_link_is_refused_by_check(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    (tmp_path / "gone").symlink_to(tmp_path / "nowhere")
    with pytest.raises(OutputError, match="notes.txt: exists and is not a folder"):
        OutputFolder(tmp_path / "notes.txt").check(["metrics.json"])
    with pytest.raises(OutputError, match="gone: is a dangling symbolic link"):
        OutputFolder(tmp_path / "gone").check(["metrics.json"])
    assert not (tmp_path / "nowhere").exists()


def test_a_long_list_of_refusals_is_cut_short(tmp_path):
    out = OutputFolder(tmp_path)
    names = [f"f{i}.txt" for i in range(10)]
    for name in names:
        (tmp_path / name).write_text("mine")
    with pytest.raises(OutputError) as info:
        out.check(names)
    assert str(info.value).splitlines()[-1] == "... and 7 more"


def test_two_outputs_of_one_name_are_refused_before_either_is_written(tmp_path):
    with pytest.raises(OutputError, match="two outputs of this command have this name"):
        OutputFolder(tmp_path).check(["navigation_1_steering.png", "navigation_1_steering.png"])
