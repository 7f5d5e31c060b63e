"""glenv.atomic: whole files or nothing, with ordinary permissions."""
import os

import pytest

from glenv.atomic import atomic_output, atomic_outputs


def test_success_replaces_with_umask_permissions(tmp_path):
    target = tmp_path / "out.png"
    target.write_bytes(b"old")
    with atomic_output(target) as tmp:
        assert tmp.endswith(".png") and os.path.dirname(tmp) == str(tmp_path)
        with open(tmp, "wb") as f:
            f.write(b"new")
    umask = os.umask(0)
    os.umask(umask)
    assert target.read_bytes() == b"new"
    assert (target.stat().st_mode & 0o777) == (0o666 & ~umask)
    assert os.listdir(tmp_path) == ["out.png"]


def test_failure_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "out.png"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with atomic_output(target) as tmp:
            with open(tmp, "wb") as f:
                f.write(b"half")
            raise RuntimeError("encoder failed")
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["out.png"]


def test_a_set_of_files_is_all_or_nothing(tmp_path, monkeypatch):
    (tmp_path / "a.png").write_bytes(b"old a")
    real_replace, calls = os.replace, []

    def replace(src, dst):  # the disk fills up on the third file
        calls.append(dst)
        if len(calls) >= 3:
            raise OSError(28, "No space left on device")
        return real_replace(src, dst)

    monkeypatch.setattr(os, "replace", replace)
    with pytest.raises(OSError):
        with atomic_outputs([tmp_path / n for n in ("a.png", "b.png", "c.png")]) as tmps:
            for tmp in tmps:
                with open(tmp, "wb") as f:
                    f.write(b"new")
    assert sorted(os.listdir(tmp_path)) == ["a.png"]
    assert (tmp_path / "a.png").read_bytes() == b"old a"
