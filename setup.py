"""pip install . : the lagat Python module (docs/python.md).

Builds the native core with CMake (torch-free: LaGAT runs MAGAT* through Eigen) and
packages it with the shipped models (model.json + model.h5). Works offline with
Debian's pip and setuptools; no build isolation, no registry:

    python3 -m venv --system-site-packages ~/lagat-env
    ~/lagat-env/bin/pip install .

LAGAT_BUILD_DIR=DIR builds in DIR (an existing build tree is used as configured;
default: build/python-package); LAGAT_JOBS=N sets the parallel jobs.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(lagat VERSION ([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no 'project(lagat VERSION x.y.z)'")
    return m.group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures and builds the _lagat target; copies the module into the package."""

    def build_extension(self, ext):
        build_dir = os.environ.get("LAGAT_BUILD_DIR") or os.path.join(ROOT, "build", "python-package")
        build_dir = os.path.abspath(build_dir)
        jobs = os.environ.get("LAGAT_JOBS") or str(os.cpu_count() or 2)
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            subprocess.check_call([
                "cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                "-DLAGAT_PYTHON=ON", "-DLAGAT_WITH_TORCH=OFF", "-DLAGAT_BUILD_TESTS=OFF",
                "-DLAGAT_PYTHON_EXECUTABLE=" + sys.executable,
            ])
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_lagat", "-j", jobs])
        built = glob.glob(os.path.join(build_dir, "python", "lagat", "_lagat*.so"))
        if len(built) != 1:
            raise RuntimeError(f"{build_dir}/python/lagat: expected one _lagat module, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


class BuildPyWithModels(build_py):
    """The package plus the shipped models, as lagat/models/<name>/."""

    def run(self):
        super().run()
        src = os.path.join(ROOT, "models")
        dst = os.path.join(self.build_lib, "lagat", "models")
        for model in sorted(os.listdir(src)):
            if not os.path.isfile(os.path.join(src, model, "model.json")):
                continue
            os.makedirs(os.path.join(dst, model), exist_ok=True)
            for name in ("model.json", "model.h5", "README.md", "train.csv", "selector.json"):
                path = os.path.join(src, model, name)
                if os.path.isfile(path):
                    shutil.copyfile(path, os.path.join(dst, model, name))


setup(
    name="lagat",
    version=project_version(),
    description="Dense multi-agent pathfinding: LaCAM* guided by a learned graph-attention policy",
    packages=["lagat"],
    package_dir={"": "python"},
    package_data={"lagat": ["__init__.pyi", "py.typed"]},
    ext_modules=[CMakeExtension("lagat._lagat")],
    cmdclass={"build_ext": CMakeBuild, "build_py": BuildPyWithModels},
    python_requires=">=3.8",
    install_requires=["numpy"],
    zip_safe=False,
)
