"""The 4.2+ extension zip that the build makes (target extension_package) is what Blender expects.

    python3 tests/package/check_extension_zip.py EXTENSION_ZIP LEGACY_ZIP PYTHON_VERSION

Checks: the manifest is at the zip's root with the add-on's files beside it (not in a folder, as in the
legacy zip); it parses as TOML with the fields Blender requires; its id and version match the legacy
add-on's bl_info; it ships exactly one compiled core, for PYTHON_VERSION; and its Blender version bounds
are the ones that Python serves (3.11: below 5.1). Blender's own validator runs on it in the chroots
(tools/blender-chroot.sh extension). Prints one line a check and "N passed, N failed".
"""

import ast
import re
import sys
import tomllib
import zipfile

extension_zip, legacy_zip, python_version = sys.argv[1:4]
results = []


def check(ok, text):
    results.append(bool(ok))
    print(("OK    " if ok else "FAIL  ") + text)


with zipfile.ZipFile(extension_zip) as archive:
    names = archive.namelist()
    manifest = tomllib.loads(archive.read("blender_manifest.toml").decode()) \
        if "blender_manifest.toml" in names else {}
with zipfile.ZipFile(legacy_zip) as archive:
    legacy_names = archive.namelist()
    init = archive.read("dance_evolution/__init__.py").decode()

check("blender_manifest.toml" in names, "the manifest is at the zip's root")
check("__init__.py" in names and not any(n.startswith("dance_evolution/") for n in names),
      "the add-on's files are at the root beside it")
required = ("schema_version", "id", "version", "name", "tagline", "maintainer", "type",
            "blender_version_min", "license")
missing = [key for key in required if key not in manifest]
check(not missing, f"the manifest has every required field (missing: {missing})")
bl_info = ast.literal_eval(re.search(r"bl_info = (\{.*?\n\})", init, re.S).group(1))
check(manifest.get("id") == "dance_evolution", f"id {manifest.get('id')!r}")
check(manifest.get("version") == ".".join(map(str, bl_info["version"])),
      f"version {manifest.get('version')!r} is bl_info's {bl_info['version']}")
check(manifest.get("type") == "add-on" and manifest.get("platforms") == ["linux-x64"],
      f"an add-on for {manifest.get('platforms')}")
tag = "cpython-" + python_version.replace(".", "")
cores = [n for n in names if re.fullmatch(r"_core\..*\.so", n)]
check(len(cores) == 1 and tag in cores[0], f"one compiled core, for Python {python_version}: {cores}")
check(sorted(n for n in names if n != "blender_manifest.toml") ==
      sorted(n[len("dance_evolution/"):] for n in legacy_names if n != "dance_evolution/"),
      "the same files as the legacy zip")
maximum = manifest.get("blender_version_max")
check(maximum == ("5.1.0" if python_version == "3.11" else None),
      f"blender_version_max {maximum!r} fits Python {python_version}")

failed = results.count(False)
print(f"{len(results) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
