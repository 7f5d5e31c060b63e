"""Find shaders/envmap/*.glsl: <repo>/shaders from a source checkout, glenv/shaders in a wheel."""
import pathlib

_HERE = pathlib.Path(__file__).resolve().parent


def shader_dir():
    for root in (_HERE.parent / "shaders", _HERE.parent.parent / "shaders"):
        if (root / "envmap").is_dir():
            return root / "envmap"
    raise FileNotFoundError(f"shaders/envmap not found next to {_HERE.parent} (broken install?)")


def load_source(name, defines=None, _seen=None):
    """GLSL text of `name` with `#include "file"` lines replaced by that file, and `defines`
    (a dict) inserted as #define lines right after #version."""
    seen = set() if _seen is None else _seen
    if name in seen:
        raise ValueError(f"recursive #include of {name}")
    seen.add(name)
    lines = []
    for line in (shader_dir() / name).read_text().splitlines():
        stripped = line.strip()
        if stripped.startswith("#include"):
            lines.append(load_source(stripped.split('"')[1], None, seen))
        else:
            lines.append(line)
            if stripped.startswith("#version") and defines:
                lines.extend(f"#define {k} {v}" for k, v in defines.items())
    return "\n".join(lines)
