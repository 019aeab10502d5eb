import pytest

from fbdcheck.load import (
    MAX_NODES,
    InputInvalid,
    Mapping,
    Scalar,
    Sequence,
    parse_yaml,
    read_problem_file,
)


def errors_of(text: str) -> list:
    with pytest.raises(InputInvalid) as info:
        parse_yaml(text)
    return info.value.errors


def test_scalars_keep_their_text_and_position():
    tree = parse_yaml("a: 0.1\nb: 1e-9\nc: 1.0e-9\nd: on\ne: 'no'\n")
    assert [tree.get(k).text for k in "abcde"] == ["0.1", "1e-9", "1.0e-9", "on", "no"]
    assert tree.get("d").kind == "bool" and tree.get("e").quoted
    assert (tree.get("c").line, tree.get("c").column) == (3, 4)


def test_nested_nodes_are_located():
    tree = parse_yaml("points:\n  C: [x, R]\n")
    vec = tree.get("points").get("C")
    assert isinstance(vec, Sequence) and isinstance(vec.items[1], Scalar)
    assert (vec.items[1].line, vec.items[1].column) == (2, 10)


def test_invalid_yaml_is_located():
    (err,) = errors_of("a: [1, 2\nb: 3\n")
    assert err.line >= 2 and "invalid YAML" in err.message


def test_object_building_tags_are_rejected_and_not_run():
    errs = errors_of("title: !!python/object/apply:os.system ['touch /tmp/pwned']\n")
    assert "not allowed" in errs[0].message and errs[0].line == 1


def test_custom_tags_are_rejected():
    assert "not allowed" in errors_of("a: !include other.yaml\n")[0].message


def test_alias_bomb_is_stopped():
    lines = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 8):
        lines.append(f"{chr(97 + i)}: &{chr(97 + i)} [" + ", ".join([f"*{chr(96 + i)}"] * 10) + "]")
    (err,) = errors_of("\n".join(lines) + "\n")
    assert str(MAX_NODES) in err.message


def test_duplicate_keys_are_reported_with_both_lines():
    (err,) = errors_of("title: a\ntitle: b\n")
    assert err.line == 2 and "line 1" in err.message


def test_empty_and_non_mapping_files():
    assert "empty" in errors_of("")[0].message
    assert "mapping" in errors_of("- a\n- b\n")[0].message


def test_oversized_input_is_rejected():
    assert "larger" in errors_of("a: " + "x" * 1_100_000)[0].message


def test_mapping_keys_are_kept_in_order():
    tree = parse_yaml("z: 1\na: 2\n")
    assert isinstance(tree, Mapping) and tree.keys() == ["z", "a"]


def test_a_tab_in_the_indentation_is_named_with_its_column():
    """Issue 19: a tab gave only `found character that cannot start any token`."""
    with pytest.raises(InputInvalid) as caught:
        parse_yaml("title: x\nbodies:\n  \tb: {mass: m}\n")
    (error,) = caught.value.errors
    assert (error.line, error.column) == (3, 3)
    assert "tab" in error.message and "YAML indents with spaces" in error.message
    with pytest.raises(InputInvalid) as other:
        parse_yaml("title: [x\n")
    assert "tab" not in other.value.errors[0].message


def test_a_pipe_or_a_device_is_read_to_its_end_or_its_limit_never_forever(tmp_path):
    """``fbdcheck check pipe.yaml`` blocked on the open; a pipe no one writes to is empty at
    once, ``/dev/zero`` stops at the size limit, a folder is refused."""
    import os

    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    cases = [
        (fifo, "the file is empty"),
        ("/dev/zero", "the limit is"),
        (tmp_path, "not a regular file"),
    ]
    for path, says in cases:
        with pytest.raises(InputInvalid) as caught:
            read_problem_file(path)
        assert says in caught.value.errors[0].message


def test_a_file_piped_in_is_read():
    """``cat problem.yaml | fbdcheck check /dev/stdin`` (the reviewer's case: refused once
    pipes were): a pipe whose writer sends the file in two pieces, read as /dev/fd/N."""
    import os
    import threading

    read_end, write_end = os.pipe()
    text = b"title: piped\nbodies: {b: {mass: m}}\n"

    def write() -> None:
        os.write(write_end, text[:10])
        os.write(write_end, text[10:])
        os.close(write_end)

    writer = threading.Thread(target=write)
    writer.start()
    try:
        tree = read_problem_file(f"/dev/fd/{read_end}")
    finally:
        writer.join(timeout=10)
        os.close(read_end)
    assert tree.get("title").text == "piped"


def test_a_byte_that_is_not_utf8_is_located_where_it_is(tmp_path):
    """A Latin-1 é on line 2 was reported at 1:1; columns count characters (é is one)."""
    path = tmp_path / "latin1.yaml"
    path.write_bytes("title: ok\n# é x ".encode() + b"\xe9\n")
    with pytest.raises(InputInvalid) as caught:
        read_problem_file(path)
    (error,) = caught.value.errors
    assert (error.line, error.column) == (2, 7)
    assert "save it as UTF-8" in error.message


def test_a_zip_archive_says_to_unzip_it(tmp_path):
    """An instructor gave Canvas's submissions.zip itself: one row, 'file is not UTF-8'."""
    import zipfile

    path = tmp_path / "submissions.zip"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("smithjohn_12345_67890_hw3.yaml", "title: x\n")
    with pytest.raises(InputInvalid) as caught:
        read_problem_file(path)
    assert caught.value.errors[0].message.startswith("a zip archive, not a problem file")


def test_a_control_character_is_located_at_its_line_and_column(tmp_path):
    """A new instructor's file with a raw ESC in a comment: "line 1, column 1: invalid YAML:
    unacceptable character … position 586". A tab keeps its own message."""
    from fbdcheck.load import InputInvalid, read_problem_file

    cases = [
        ("title: x\n# a comment \x1b[31m red\ngiven: {m: kg}\n", (2, 13)),
        # found by review: libyaml counts bytes (θ is two), and \r alone breaks a line too
        ("title: θθθ\ngiven: {θ: rad}\n# θθ \x1b\n", (3, 6)),
        ("title: x\r# one\r# two \x07\r", (3, 7)),
        ("\ufefftitle: x\n  # \x07\n", (2, 5)),
    ]
    for i, (text, at) in enumerate(cases):
        path = tmp_path / f"hw{i}.yaml"
        path.write_bytes(text.encode("utf-8"))
        with pytest.raises(InputInvalid) as caught:
            read_problem_file(path)
        (error,) = caught.value.errors
        assert (error.line, error.column) == at, (text, error)
        assert error.message.startswith("a control character (U+00")
