"""Ships the top-level shaders/ folder inside the wheel as glenv/shaders (see glenv/shaders_path)."""
import pathlib
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithShaders(build_py):
    def run(self):
        super().run()
        source = pathlib.Path(__file__).parent / "shaders"
        target = pathlib.Path(self.build_lib) / "glenv" / "shaders"
        shutil.copytree(source, target, dirs_exist_ok=True)


setup(cmdclass={"build_py": BuildPyWithShaders})
