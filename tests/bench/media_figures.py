"""What the scripts that measure the `dancevo` command on every song of ../shared/media share: their
common arguments, the songs, each song's kind, and running the command."""

import argparse
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SONG_ENDINGS = (".ogg", ".flac", ".mp3", ".wav", ".mid")


def parser_for(doc):
    """An argument parser with --dancevo and --media, described by the script's first doc line."""
    parser = argparse.ArgumentParser(description=doc.split("\n")[0])
    parser.add_argument("--dancevo", default=os.path.join(ROOT, "build", "cpp", "cli", "dancevo"))
    parser.add_argument("--media", default=os.path.join(ROOT, "..", "shared", "media"))
    return parser


def songs_in(media, script):
    """Every song in `media`, sorted; exits naming `script` when there is none."""
    songs = sorted(os.path.join(media, f) for f in os.listdir(media) if f.endswith(SONG_ENDINGS))
    if not songs:
        sys.exit(f"{script}: no songs in {media}")
    return songs


def kind_of(song):
    return "midi" if song.endswith(".mid") else "audio"


def run(args):
    """The command's standard output; raises when it fails."""
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout
