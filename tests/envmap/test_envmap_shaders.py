"""The GLSL resolver: shaders/envmap from a checkout, glenv/shaders/envmap inside a wheel."""
import pytest

from glenv.envmap import shaderpath


def test_source_tree_layout_is_found():
    folder = shaderpath.shader_dir()
    assert (folder / "convert.frag").is_file() and (folder / "params.glsl").is_file()


def test_wheel_layout_is_preferred(tmp_path, monkeypatch):
    pkg = tmp_path / "glenv" / "envmap"
    (tmp_path / "glenv" / "shaders" / "envmap").mkdir(parents=True)
    pkg.mkdir()
    monkeypatch.setattr(shaderpath, "_HERE", pkg)
    assert shaderpath.shader_dir() == tmp_path / "glenv" / "shaders" / "envmap"


def test_missing_shaders_say_where_they_were_looked_for(tmp_path, monkeypatch):
    monkeypatch.setattr(shaderpath, "_HERE", tmp_path / "a" / "b")
    with pytest.raises(FileNotFoundError, match="shaders/envmap not found"):
        shaderpath.shader_dir()


def test_includes_and_defines():
    text = shaderpath.load_source("convert.frag", {"SRC_PARAM": 3, "FILTER": 1})
    lines = text.splitlines()
    assert lines[0] == "#version 330" and lines[1] == "#define SRC_PARAM 3" and lines[2] == "#define FILTER 1"
    assert "vec2 latlong_uv(vec3 d)" in text and "#include" not in text
