"""Reading and writing the add-on's small text files (dancer files, bone maps) the same careful way.

Reading turns OSError and bad UTF-8 into a ValueError naming the file, so the animator sees which file
and what is wrong. Writing goes to a temporary file in the target's folder, flushed to disk, then renamed
over the target (os.replace is atomic within one file system), so a crash never leaves half a file.
"""

import os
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


def write_text_atomically(path, text, prefix):
    """Write `text` (UTF-8) to `path` through a temporary file `prefix`*.tmp beside it; on any failure
    the temporary file is removed, `path` is as it was, and the exception passes through."""
    directory = os.path.dirname(path) or "."
    handle, temporary = tempfile.mkstemp(prefix=prefix, suffix=".tmp", dir=directory)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            # mkstemp makes the file private (0600); a dancer file or bone map is shared work, so it
            # gets the permissions an ordinary new file would (0666 less the umask).
            os.fchmod(stream.fileno(), new_file_mode())
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise
