# The hardpoint Python module for pip (pyproject.toml): CMake configures and builds the
# hardpoint_python target (python/CMakeLists.txt) for the interpreter running pip, and the
# module it makes is the package. HARDPOINT_BUILD_DIR names an existing CMake build to reuse
# (nothing is rebuilt that is up to date); otherwise a new one is made under setuptools' own
# build directory. HARDPOINT_CMAKE_ARGS adds configure options (e.g. a compiler launcher).
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent


def version():
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(hardpoint VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(os.environ.get("HARDPOINT_BUILD_DIR") or Path(self.build_temp).resolve() / "cmake")
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            "-DHARDPOINT_BUILD_TESTS=OFF", "-DHARDPOINT_BUILD_BENCHMARKS=OFF",
                            "-DHARDPOINT_WITH_MPI=OFF", f"-DPython_EXECUTABLE={sys.executable}",
                            *shlex.split(os.environ.get("HARDPOINT_CMAKE_ARGS", ""))], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "hardpoint_python",
                        "-j", str(os.cpu_count() or 1)], check=True)
        modules = sorted((build / "python").glob("hardpoint*.so"))
        if len(modules) != 1:
            sys.exit(f"setup.py: expected one module in {build / 'python'}, found {len(modules)}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(modules[0], target)


# The module alone: no Python packages (the folders here are C++ libraries).
setup(version=version(), packages=[], py_modules=[], ext_modules=[Extension("hardpoint", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
