"""Builds imbbop's extension module with CMake for pip (pyproject.toml has the metadata).

pip install --no-build-isolation .  configures a Release build of the module alone in
build-pip/ (IMBBOP_PYTHON=ON, no tests, benchmarks or CLI) for the interpreter running pip, and
places imbbop/_imbbop*.so in the package. IMBBOP_CMAKE_ARGS adds CMake options.
"""
import os
import shlex
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        out = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))
        build = os.path.join(ROOT, "build-pip")
        args = [
            "-DCMAKE_BUILD_TYPE=Release", "-DIMBBOP_PYTHON=ON", "-DIMBBOP_TESTS=OFF",
            "-DIMBBOP_BENCH=OFF", "-DIMBBOP_TOOLS=OFF", f"-DPython_EXECUTABLE={sys.executable}",
        ] + shlex.split(os.environ.get("IMBBOP_CMAKE_ARGS", ""))
        jobs = str(os.cpu_count() or 2)
        subprocess.run(["cmake", "-S", ROOT, "-B", build] + args, check=True)
        subprocess.run(["cmake", "--build", build, "-j", jobs, "--target", "_imbbop"], check=True)
        built = os.path.join(build, "python", "imbbop")
        os.makedirs(out, exist_ok=True)
        for name in os.listdir(built):
            if name.startswith("_imbbop") and name.endswith(".so"):
                self.copy_file(os.path.join(built, name), os.path.join(out, name))


setup(ext_modules=[CMakeExtension("imbbop._imbbop")], cmdclass={"build_ext": CMakeBuild})
