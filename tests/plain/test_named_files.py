"""Every file the repository's documents point at exists: each path named in a Python docstring (module,
class or function) and each link of a Markdown file.

A docstring's name of a source or document file (.py, .pyi, .md, .cpp, .hpp, .cmake, .sh, .toml,
CMakeLists.txt) counts when a file of the repository has that path, or ends with it ("files.py",
"pure/files.py"); names with placeholders (<...>, *, {...}) and a path's own folder ("tests/addon/") are
not files. A path outside the repository (absolute, or climbing out with ../) never counts: what the
project documents must be in the project. A Markdown link is read from its file's folder, as a reader's
viewer does; web links and #anchors are not files.
"""

import ast
import os
import re
import subprocess
import unittest

import plain

EXTENSIONS = ("py", "pyi", "md", "cpp", "hpp", "cmake", "sh", "toml")
NAMED = re.compile(r"(?<![\w/.<-])(\.{0,2}/?[\w./-]*?(?:[\w-]+\.(?:" + "|".join(EXTENSIONS) +
                   r")|CMakeLists\.txt))(?![\w<>*{}-])")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
PLACEHOLDER = re.compile(r"[<>*{}]")


IGNORED_FOLDERS = ("build", ".git", "node_modules", "__pycache__")  # outside a git checkout


def tracked_files():
    """The repository's files: git's list (tracked, and new ones it does not ignore), or, without git
    (a source tarball, a chroot), every file below the root but build folders and dependencies."""
    try:
        listing = subprocess.run(["git", "-C", plain.REPOSITORY, "ls-files", "-z", "--cached", "--others",
                                  "--exclude-standard"], check=True, capture_output=True, text=True).stdout
        names = listing.split("\0")
    except (OSError, subprocess.CalledProcessError):
        names = []
        for folder, subfolders, files in os.walk(plain.REPOSITORY):
            subfolders[:] = [f for f in subfolders if not f.startswith(IGNORED_FOLDERS)]
            names += [os.path.relpath(os.path.join(folder, f), plain.REPOSITORY) for f in files]
    return [name for name in names if name and os.path.exists(os.path.join(plain.REPOSITORY, name))]


def docstrings(path):
    with open(path, encoding="utf-8") as handle:
        tree = ast.parse(handle.read(), path)
    for node in [tree] + [n for n in ast.walk(tree)
                          if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))]:
        text = ast.get_docstring(node, clean=False)
        if text:
            yield getattr(node, "lineno", 1), text


def named_paths(text):
    for match in NAMED.finditer(text):
        name = match.group(1).rstrip(".")
        start = match.start(1)
        if PLACEHOLDER.search(text[max(0, start - 1):match.end(1) + 1]):
            continue
        yield name


class NamedFilesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.files = tracked_files()

    def known(self, name):
        if name.startswith("/") or name.startswith("../") or "/../" in name:
            return False
        name = name[2:] if name.startswith("./") else name
        return any(f == name or f.endswith("/" + name) for f in self.files)

    def test_files_named_in_docstrings_exist(self):
        missing = []
        for relative in (f for f in self.files if f.endswith(".py")):
            for line, text in docstrings(os.path.join(plain.REPOSITORY, relative)):
                missing += [f"{relative}:{line}: {name}" for name in named_paths(text) if not self.known(name)]
        self.assertEqual(missing, [], "docstrings name files that are not in the repository:\n" + "\n".join(missing))

    def test_markdown_links_point_at_files_that_exist(self):
        missing = []
        for relative in (f for f in self.files if f.endswith(".md")):
            with open(os.path.join(plain.REPOSITORY, relative), encoding="utf-8") as handle:
                text = handle.read()
            for target in LINK.findall(text):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                    continue
                path = os.path.normpath(os.path.join(os.path.dirname(relative), target.split("#")[0]))
                inside = not path.startswith("..") and not os.path.isabs(path)
                if not (inside and os.path.exists(os.path.join(plain.REPOSITORY, path))):
                    missing.append(f"{relative}: {target}")
        self.assertEqual(missing, [], "Markdown links to files that are not in the repository")

    def test_the_checks_see_what_they_look_for(self):
        # The rules themselves, on names like the ones this test was written for.
        text = ("see BLENDER-NOTES.md and cpp/motion/BONE_MAPS.md; scene/song.py; /tmp/dancevo/bake_api.md; "
                "tests/addon/test_window*.py, _core.cpython-3XY-<platform>.so, build/dance_evolution-<v>.zip")
        self.assertEqual(list(named_paths(text)),
                         ["BLENDER-NOTES.md", "cpp/motion/BONE_MAPS.md", "scene/song.py", "/tmp/dancevo/bake_api.md"])
        self.assertEqual([self.known(n) for n in named_paths(text)], [False, True, True, False])


if __name__ == "__main__":
    unittest.main()
