"""An in-tree PEP 517 build backend for the hbird Python module.

`pip install .` calls build_wheel: CMake configures the project for the
interpreter running pip (HBIRD_PYTHON_EXECUTABLE), builds only the module
target, and this file packs the module and its type stubs into a wheel.
It needs no package from PyPI (the build is offline): the compiler, CMake,
pybind11 and the libraries come from Debian (scripts/setup.sh).

An interpreter without numpy is refused before anything is built, with
one line naming an interpreter that has it.
"""
import base64
import hashlib
import os
import pathlib
import re
import subprocess
import sys
import sysconfig
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEBIAN_PYTHON = "/usr/bin/python3"


class BuildError(SystemExit):
    """Ends the build with one line (pip prints it) and exit code 1."""

    def __init__(self, message):
        super().__init__("hbird: error: " + message)


def _version():
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(hbird VERSION ([0-9.]+)", text)
    if not match:
        raise BuildError("CMakeLists.txt: expected 'project(hbird VERSION X.Y.Z'")
    return match.group(1)


def _check_numpy():
    # pip's isolated build environment hides the interpreter's own
    # site-packages from this process, so ask a clean child of the same
    # interpreter whether numpy is importable where the module will run.
    environment = {k: v for k, v in os.environ.items()
                   if not k.startswith("PYTHON") and k != "PIP_BUILD_TRACKER"}
    probe = subprocess.run([sys.executable, "-c", "import numpy"],
                           env=environment, capture_output=True)
    if probe.returncode != 0:
        hint = (f"{DEBIAN_PYTHON} -m pip install --break-system-packages . "
                f"(or in a venv made by '{DEBIAN_PYTHON} -m venv "
                "--system-site-packages')")
        raise BuildError(
            f"the Python module needs numpy, which {sys.executable} does not "
            f"have; Debian's {DEBIAN_PYTHON} has it (python3-numpy): {hint}")


def _wheel_tag():
    interpreter = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{interpreter}-{interpreter}-{platform}"


def _build_module(build_dir, configured):
    configure = [
        "cmake", "-S", str(ROOT), "-B", str(build_dir),
        "-DCMAKE_BUILD_TYPE=Release",
        f"-DHBIRD_PYTHON_EXECUTABLE={sys.executable}",
    ]
    build = ["cmake", "--build", str(build_dir), "--target", "hbird_python",
             f"-j{os.cpu_count() or 1}"]
    # A tree configured already (HBIRD_PIP_BUILD_DIR, e.g. the test suite's
    # own build) is only brought up to date.
    for command in ([build] if configured else [configure, build]):
        if subprocess.run(command).returncode != 0:
            raise BuildError(f"'{' '.join(command)}' failed (its output is above)")
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    module = build_dir / "python" / f"hbird{suffix}"
    if not module.is_file():
        raise BuildError(f"{module}: the build did not produce the module")
    return module


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest())
    return f"{name},sha256={digest.rstrip(b'=').decode()},{len(data)}"


def _dist_info():
    """The dist-info directory's name and its METADATA and WHEEL files."""
    version = _version()
    metadata = (f"Metadata-Version: 2.1\nName: hbird\nVersion: {version}\n"
                "Summary: Python bindings of hbird (MuJoCo ILC testbench)\n"
                "Requires-Python: >=3.11\nRequires-Dist: numpy\n")
    wheel = (f"Wheel-Version: 1.0\nGenerator: hbird_build\n"
             f"Root-Is-Purelib: false\nTag: {_wheel_tag()}\n")
    return f"hbird-{version}.dist-info", {"METADATA": metadata, "WHEEL": wheel}


def _write_wheel(wheel_directory, files):
    dist_info, info_files = _dist_info()
    contents = dict(files)
    for name, text in info_files.items():
        contents[f"{dist_info}/{name}"] = text.encode()
    record = [_record_line(name, data) for name, data in contents.items()]
    record.append(f"{dist_info}/RECORD,,")
    contents[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    name = f"hbird-{_version()}-{_wheel_tag()}.whl"
    path = pathlib.Path(wheel_directory) / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        for member, data in contents.items():
            archive.writestr(member, data)
    return name


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    _check_numpy()
    dist_info, info_files = _dist_info()
    directory = pathlib.Path(metadata_directory) / dist_info
    directory.mkdir(parents=True, exist_ok=True)
    for name, text in info_files.items():
        (directory / name).write_text(text, encoding="utf-8")
    return dist_info


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    _check_numpy()
    given = os.environ.get("HBIRD_PIP_BUILD_DIR")
    build_dir = pathlib.Path(given) if given else ROOT / "build" / f"pip-{_wheel_tag()}"
    module = _build_module(build_dir, configured=bool(given))
    files = {module.name: module.read_bytes()}
    stubs = ROOT / "hbird" / "python" / "hbird.pyi"
    if stubs.is_file():
        files["hbird.pyi"] = stubs.read_bytes()
    return _write_wheel(wheel_directory, files)


def get_requires_for_build_sdist(config_settings=None):
    return []


def build_sdist(sdist_directory, config_settings=None):
    raise BuildError("no source distribution: install from a clone (pip install .)")
