"""A PEP 517 build backend for `pip install .`, with nothing to download.

It builds the Python module with CMake (the same build as `cmake --build build`) and packs
build/python/stickslip/ into a wheel, the drawing modules copied in beside the extension. The
build folder is build/ at the repository's root, or STICKSLIP_BUILD_DIR. The package metadata
is the [project] table of pyproject.toml.
"""
import base64
import hashlib
import os
import pathlib
import subprocess
import sys
import sysconfig
import tomllib
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[3]


def _project():
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def _build_dir(config_settings):
    chosen = (config_settings or {}).get("build-dir") or os.environ.get("STICKSLIP_BUILD_DIR")
    return pathlib.Path(chosen).resolve() if chosen else ROOT / "build"


def _build(build):
    # The build's output goes to stderr: pip shows it with -v and keeps stdout for itself.
    if not (build / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"], check=True,
                       stdout=sys.stderr)
    subprocess.run(["cmake", "--build", str(build), "--target", "stickslip_python", "-j", str(os.cpu_count() or 2)],
                   check=True, stdout=sys.stderr)
    return build / "python" / "stickslip"


def _tag():
    python = "cp%d%d" % sys.version_info[:2]
    return "%s-%s-%s" % (python, python, sysconfig.get_platform().replace("-", "_").replace(".", "_"))


def _metadata(project):
    lines = ["Metadata-Version: 2.1", "Name: " + project["name"], "Version: " + project["version"],
             "Summary: " + project.get("description", ""), "Requires-Python: " + project.get("requires-python", "")]
    lines += ["Requires-Dist: " + d for d in project.get("dependencies", [])]
    for extra, deps in project.get("optional-dependencies", {}).items():
        lines.append("Provides-Extra: " + extra)
        lines += ["Requires-Dist: %s; extra == \"%s\"" % (d, extra) for d in deps]
    return "\n".join(lines) + "\n"


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (name, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    project = _project()
    package = _build(_build_dir(config_settings))
    dist_info = "%s-%s.dist-info" % (project["name"], project["version"])
    wheel = "%s-%s-%s.whl" % (project["name"], project["version"], _tag())
    files = []
    for path in sorted(package.iterdir()):
        if path.suffix in (".py", ".so") and not path.name.startswith("."):
            files.append(("stickslip/" + path.name, path.resolve().read_bytes()))  # links: the modules' files
    files.append((dist_info + "/METADATA", _metadata(project).encode()))
    files.append((dist_info + "/WHEEL", ("Wheel-Version: 1.0\nGenerator: stickslip_build\nRoot-Is-Purelib: false\n"
                                          "Tag: %s\n" % _tag()).encode()))
    files.append((dist_info + "/top_level.txt", b"stickslip\n"))
    record = [_record_line(name, data) for name, data in files] + [dist_info + "/RECORD,,"]
    files.append((dist_info + "/RECORD", ("\n".join(record) + "\n").encode()))
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files:
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if name.endswith(".so") else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    return wheel
