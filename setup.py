"""pip's build of the Python module rmdf: setuptools runs CMake for the extension rmdf._rmdf (the
library and its pybind11 module; no tests, benchmarks or command-line programs) and packages it
with python/rmdf/__init__.py.

    python3 -m venv --system-site-packages ENV && ENV/bin/pip install --no-build-isolation .

RMDF_BUILD_DIR names the CMake build directory (default build-pip/ in the source tree); an
existing, configured one is built as it is (its options kept), so a developer's build/ serves.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SRC = pathlib.Path(__file__).parent.resolve()
(SRC / "build-pip").mkdir(exist_ok=True)  # (setuptools' staging and egg-info, below)
VERSION = re.search(r"project\(rmdf VERSION ([0-9.]+)", (SRC / "CMakeLists.txt").read_text()).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("RMDF_BUILD_DIR") or SRC / "build-pip").resolve()
        if shutil.which("cmake") is None:
            sys.exit("rmdf: cmake is not installed (apt-get install cmake; scripts/setup.sh installs what the build needs)")
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(SRC), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", "-DRMDF_BUILD_TESTS=OFF",
                                   "-DRMDF_BUILD_BENCHMARKS=OFF", "-DRMDF_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_rmdf", "-j", str(os.cpu_count() or 2)])
        built = sorted((build / "python" / "rmdf").glob("_rmdf*.so"))
        if not built:
            sys.exit(f"rmdf: the build in {build} made no python/rmdf/_rmdf*.so")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    name="rmdf",
    version=VERSION,
    description="Rational rotation-minimizing directed frames for camera motion, certified",
    packages=["rmdf"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("rmdf._rmdf")],
    cmdclass={"build_ext": CMakeBuild},
    install_requires=["numpy"],
    python_requires=">=3.9",
    zip_safe=False,
    # (setuptools' own staging apart from CMake's build directories)
    options={"build": {"build_base": str(SRC / "build-pip" / "setuptools")}, "egg_info": {"egg_base": str(SRC / "build-pip")}},
)
