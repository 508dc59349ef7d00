"""Writing an exported file atomically: the exporter writes a temporary file beside the target, which
replaces the target (os.replace) only once the exporter has finished without an error.

So a failed or interrupted export leaves any earlier file whole, and a reader (a game engine watching
the folder, a farm job) never sees half a file. The temporary file is in the same folder because
os.replace is atomic only within one file system. Its name keeps the target's extension, since
Blender's glTF exporter changes a path whose extension does not match its format.
"""

import contextlib
import os
import tempfile


def check_writable_folder(path):
    """Raise ValueError naming `path` unless its folder exists and a file can be created in it."""
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise ValueError(f"{path}: cannot write it (the folder {folder} does not exist)")
    if os.path.isdir(path):
        raise ValueError(f"{path}: cannot write it (it is a folder)")
    try:
        handle, probe = tempfile.mkstemp(prefix=".dancevo-probe-", dir=folder)
    except OSError as error:
        raise ValueError(f"{path}: cannot write it ({error.strerror or error})") from error
    os.close(handle)
    os.remove(probe)


@contextlib.contextmanager
def atomic_output(path):
    """Yield a temporary path beside `path`; on leaving without an exception it becomes `path`.

    The caller writes the temporary file (it exists, empty, when yielded). On an exception it is
    removed and `path` is untouched. OSError while creating or renaming becomes ValueError naming
    `path`; any other exception passes through unchanged.
    """
    folder = os.path.dirname(path) or "."
    stem, extension = os.path.splitext(os.path.basename(path))
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{stem}-", suffix=f".tmp{extension}", dir=folder)
    except OSError as error:
        raise ValueError(f"{path}: cannot write it ({error.strerror or error})") from error
    os.close(handle)
    try:
        yield temporary
        if os.path.getsize(temporary) == 0:
            raise ValueError(f"{path}: the exporter wrote nothing")
        try:
            os.replace(temporary, path)
        except OSError as error:
            raise ValueError(f"{path}: cannot write it ({error.strerror or error})") from error
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
