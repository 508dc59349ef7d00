"""pure/files.py, the add-on's one writer: atomic, ordinary permissions, and what the path is stays what
it is (a FIFO stays a FIFO, a link stays a link, /dev/null stays a device)."""

import os
import stat
import tempfile
import threading
import unittest

import plain  # noqa: F401  (puts the pure subpackage on sys.path)
from pure import files


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


class FolderTest(unittest.TestCase):
    def setUp(self):
        self._folder = tempfile.TemporaryDirectory(prefix="dancevo-plain-")
        self.folder = self._folder.name

    def tearDown(self):
        self._folder.cleanup()

    def path(self, *names):
        return os.path.join(self.folder, *names)

    def listing(self, *names):
        return sorted(os.listdir(self.path(*names)))

    @staticmethod
    def read(path):
        with open(path, "rb") as handle:
            return handle.read()


class AtomicWriteTests(FolderTest):
    def test_a_new_file_gets_the_mode_of_any_new_file_and_no_temporary_stays(self):
        target = self.path("dancer.json")
        files.write_text(target, "first")
        files.write_text(target, "second, longer")
        self.assertEqual(self.read(target), b"second, longer")
        self.assertEqual(self.listing(), ["dancer.json"])
        self.assertEqual(stat.S_IMODE(os.stat(target).st_mode), 0o666 & ~_umask())

    def test_an_export_through_atomic_output_is_not_private(self):
        # Issue 14, item 13: exported .glb and .fbx files were 0600 (mkstemp's mode).
        target = self.path("dancers_1_2.glb")
        with files.atomic_output(target) as temporary:
            self.assertTrue(temporary.endswith(".glb"), temporary)  # glTF's exporter keeps it then
            self.assertEqual(os.path.dirname(temporary), self.folder)
            with open(temporary, "wb") as handle:
                handle.write(b"glTF")
        self.assertEqual(stat.S_IMODE(os.stat(target).st_mode), 0o666 & ~_umask())
        self.assertEqual(self.listing(), ["dancers_1_2.glb"])

    def test_a_failure_inside_leaves_the_old_file_and_no_temporary(self):
        target = self.path("scene.blend")
        files.write_bytes(target, b"old")
        with self.assertRaises(KeyError):
            with files.atomic_output(target) as temporary:
                with open(temporary, "wb") as handle:
                    handle.write(b"half")
                raise KeyError("the exporter failed")
        self.assertEqual(self.read(target), b"old")
        self.assertEqual(self.listing(), ["scene.blend"])

    def test_a_missing_folder_and_a_folder_in_the_way_name_the_path(self):
        missing = self.path("no such folder", "map.json")
        with self.assertRaisesRegex(ValueError, f"^{missing}: cannot write it \\(No such file or directory\\)$"):
            files.write_text(missing, "{}")
        with self.assertRaisesRegex(ValueError, "does not exist"):
            files.check_writable(missing)
        os.mkdir(self.path("taken"))
        with self.assertRaisesRegex(ValueError, "it is a folder"):
            files.check_writable(self.path("taken"))
        with self.assertRaisesRegex(ValueError, f"^{self.path('taken')}: cannot write it"):
            files.write_text(self.path("taken"), "{}")
        self.assertEqual(self.listing(), ["taken"])

    def test_reading_names_the_file(self):
        with self.assertRaisesRegex(ValueError, "cannot read it"):
            files.read_text(self.path("absent.json"), "dancer file")
        files.write_bytes(self.path("latin.json"), b"\xff\xfe")
        with self.assertRaisesRegex(ValueError, "not a dancer file \\(not UTF-8 text"):
            files.read_text(self.path("latin.json"), "dancer file")


class PathKindTests(FolderTest):
    def fifo_with_reader(self, name):
        """A FIFO in the folder and a thread reading it (opening blocks until a writer comes): (path,
        thread, list that receives what was read)."""
        fifo = self.path(name)
        os.mkfifo(fifo)
        received = []
        reader = threading.Thread(target=lambda: received.append(self.read(fifo)))
        reader.start()
        return fifo, reader, received

    def test_a_fifo_is_written_in_place_and_stays_a_fifo(self):
        fifo, reader, received = self.fifo_with_reader("pulses.png")
        files.check_writable(fifo)
        files.write_bytes(fifo, b"\x89PNG picture")
        reader.join(10)
        self.assertEqual(received, [b"\x89PNG picture"])
        self.assertTrue(stat.S_ISFIFO(os.lstat(fifo).st_mode))
        self.assertEqual(self.listing(), ["pulses.png"])

    def test_an_exporter_writing_into_a_fifo_goes_through_a_temporary_elsewhere(self):
        fifo, reader, received = self.fifo_with_reader("dancer_1.fbx")
        with files.atomic_output(fifo) as temporary:
            self.assertTrue(temporary.endswith(".fbx"))
            with open(temporary, "wb") as handle:
                handle.write(b"Kaydara FBX Binary")
        reader.join(10)
        self.assertEqual(received, [b"Kaydara FBX Binary"])
        self.assertFalse(os.path.exists(temporary))
        self.assertTrue(stat.S_ISFIFO(os.lstat(fifo).st_mode))

    def test_a_symlink_stays_a_link_and_its_target_is_replaced_atomically(self):
        os.mkdir(self.path("store"))
        os.mkdir(self.path("job"))
        real = self.path("store", "dancer.json")
        files.write_text(real, "old")
        link = self.path("job", "dancer.json")
        os.symlink(os.path.join("..", "store", "dancer.json"), link)  # relative, read from its folder
        files.check_writable(link)
        files.write_text(link, "new")
        self.assertTrue(os.path.islink(link))
        self.assertEqual(os.readlink(link), os.path.join("..", "store", "dancer.json"))
        self.assertEqual(self.read(real), b"new")
        self.assertEqual(self.listing("store"), ["dancer.json"])
        self.assertEqual(self.listing("job"), ["dancer.json"])

    def test_a_dangling_link_gets_its_file_and_a_loop_is_refused(self):
        os.symlink(self.path("made.csv"), self.path("link.csv"))
        files.write_text(self.path("link.csv"), "made through the link")
        self.assertTrue(os.path.islink(self.path("link.csv")))
        self.assertEqual(self.read(self.path("made.csv")), b"made through the link")
        os.symlink("b", self.path("a"))
        os.symlink("a", self.path("b"))
        with self.assertRaisesRegex(ValueError, "too many levels of symbolic links"):
            files.write_text(self.path("a"), "x")
        self.assertTrue(os.path.islink(self.path("a")))

    @unittest.skipUnless(os.geteuid() == 0, "only root could replace /dev/null")
    def test_dev_null_stays_a_character_device(self):
        files.check_writable("/dev/null")
        files.write_text("/dev/null", "discarded")
        with files.atomic_output("/dev/null") as temporary:
            with open(temporary, "wb") as handle:
                handle.write(b"an export nobody wants")
        self.assertTrue(stat.S_ISCHR(os.lstat("/dev/null").st_mode))
        self.assertEqual([n for n in os.listdir("/dev") if n.startswith(".null")], [])


if __name__ == "__main__":
    unittest.main()
