"""Reading and writing the add-on's files the same careful way: the add-on's one writer.

Reading turns OSError and bad UTF-8 into a ValueError naming the file, so the animator sees which file
and what is wrong.

Writing (write_text, write_bytes, and atomic_output for Blender's exporters and renderers, which write to
a path themselves) goes to a temporary file beside the target, flushed to disk, then renamed over the
target (os.replace is atomic within one file system): a failure leaves the old file whole and no
temporary, and a reader (a game engine watching the folder, a farm job) never sees half a file. The
temporary keeps the target's extension (Blender's glTF exporter changes a path whose extension does not
match its format) and gets the mode any new file gets (0666 less the umask), not mkstemp's private 0600.

The rename replaces whatever the path was, so two kinds of path are written otherwise, as the core's
writer does (cpp/common/atomic_file.cpp):
- a path that exists and is neither a regular file nor a folder (a device such as /dev/null, a FIFO) is
  written in place, and stays what it is;
- a symbolic link stays a link: the temporary goes beside the file the link points at and is renamed
  onto that file.
Every OSError while writing becomes ValueError "PATH: cannot write it (reason)", PATH as the caller gave it.
"""

import contextlib
import os
import shutil
import stat
import tempfile


def read_text(path, kind):
    """(absolute path, its UTF-8 text); ValueError naming the file, `kind` says what it should be
    ("dancer file", "bone map")."""
    full = os.path.abspath(path)
    try:
        with open(full, encoding="utf-8") as handle:
            return full, handle.read()
    except OSError as error:
        raise ValueError(f"{full}: cannot read it ({error.strerror or error})") from error
    except UnicodeDecodeError as error:
        raise ValueError(f"{full}: not a {kind} (not UTF-8 text: {error.reason})") from error


def new_file_mode():
    """The mode an ordinary new file gets here: 0666 less the umask (mkstemp's files are 0600)."""
    mask = os.umask(0)  # the only way to read the umask is to set it: put it straight back
    os.umask(mask)
    return 0o666 & ~mask


def _cannot_write(path, error):
    return ValueError(f"{path}: cannot write it ({getattr(error, 'strerror', None) or error})")


def destination(path):
    """The file that writing `path` replaces: `path`, or the file its symbolic links lead to."""
    full = os.path.realpath(path)
    if os.path.islink(full):  # realpath stops on a loop of links
        raise ValueError(f"{path}: cannot write it (too many levels of symbolic links)")
    return full


def is_special(path):
    """True if `path` exists and is neither a regular file nor a folder (a device, a FIFO, a socket)."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def check_writable(path):
    """Raise ValueError naming `path` unless it can be written: its folder exists and a file can be
    created in it (probed), or it is a device or FIFO open for writing."""
    target = destination(path)
    folder = os.path.dirname(target) or "."
    if os.path.isdir(target):
        raise ValueError(f"{path}: cannot write it (it is a folder)")
    if is_special(target):
        if not os.access(target, os.W_OK):
            raise ValueError(f"{path}: cannot write it (Permission denied)")
        return
    if not os.path.isdir(folder):
        raise ValueError(f"{path}: cannot write it (the folder {folder} does not exist)")
    try:
        handle, probe = tempfile.mkstemp(prefix=".dancevo-probe-", dir=folder)
    except OSError as error:
        raise _cannot_write(path, error) from error
    os.close(handle)
    os.remove(probe)


def _new_temporary(target):
    """An empty file beside `target` (same folder: the rename stays atomic), mode of a new file."""
    folder, name = os.path.split(target)
    stem, extension = os.path.splitext(name)
    handle, temporary = tempfile.mkstemp(prefix=f".{stem}-", suffix=f".tmp{extension}", dir=folder or ".")
    try:
        os.fchmod(handle, new_file_mode())
    finally:
        os.close(handle)
    return temporary


def _copy_into(source, special):
    """A device or FIFO gets the bytes in place (no fsync: a FIFO or a terminal cannot be synced)."""
    with open(source, "rb") as reading, open(special, "wb") as writing:
        shutil.copyfileobj(reading, writing)


def _sync(path):
    with open(path, "rb") as handle:
        os.fsync(handle.fileno())


@contextlib.contextmanager
def atomic_output(path):
    """Yield a temporary path beside `path` (it exists, empty); leaving without an exception makes it
    `path` (see the module's text for devices, FIFOs and links).

    The caller writes the temporary file, or has Blender write it. On an exception it is removed and
    `path` is untouched; OSError while creating or renaming becomes ValueError naming `path`; any other
    exception passes through unchanged.
    """
    target = destination(path)
    special = is_special(target)
    try:
        temporary = _new_temporary(target if not special else os.path.join(tempfile.gettempdir(),
                                                                           os.path.basename(target)))
    except OSError as error:
        raise _cannot_write(path, error) from error
    try:
        yield temporary
        try:
            if special:
                _copy_into(temporary, target)
            else:
                _sync(temporary)
                os.replace(temporary, target)
        except OSError as error:
            raise _cannot_write(path, error) from error
    finally:
        if os.path.lexists(temporary):
            os.remove(temporary)


def write_bytes(path, data):
    """Write `data` to `path` atomically (see the module's text); ValueError naming `path` on failure,
    `path` as it was."""
    with atomic_output(path) as temporary:
        try:
            with open(temporary, "wb") as stream:
                stream.write(data)
        except OSError as error:
            raise _cannot_write(path, error) from error


def write_text(path, text):
    """Write `text` as UTF-8 to `path` atomically (see write_bytes)."""
    write_bytes(path, text.encode("utf-8"))
