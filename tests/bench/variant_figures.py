"""Issue 16's figures for the variants a mutate click shows, on every song in ../shared/media.

    python3 tests/bench/variant_figures.py [--dancevo build/cpp/cli/dancevo] [--media ../shared/media]
                                           [--seeds 1 2 3 4 5] [--power 0.1 0.5 1.0] [--motion paper]
                                           [--reach Q] [--regions on|off] [--json OUT.json]

For each song and seed, a new population of the song's kind (`dancevo population new --seed S`) is
measured by `dancevo eval-mutation --rounds 1` (the clip measure: eight 3-second clips; five picks,
four variants each, against twelve unrelated dancers): the ratio of plain mutants and of the four a
click shows (the most different of 24), and how much the shown four differ from each other against
four plain mutants (the gain; aim >= 1.5 at the default power). Prints medians over the seeds.
"""

import json
import os
import statistics
import sys
import tempfile

from media_figures import kind_of, parser_for, run, songs_in

def main():
    parser = parser_for(__doc__)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    parser.add_argument("--power", type=float, nargs="+", default=[0.1, 0.5, 1.0])
    parser.add_argument("--motion", choices=("musical", "paper"), help="dance with this model (default: the file's)")
    parser.add_argument("--reach", type=float, help="eval-mutation --reach: try another choice")
    parser.add_argument("--regions", choices=("on", "off"),
                        help="eval-mutation --regions: whole-body clicks with or without candidates of one region")
    parser.add_argument("--json", help="also write every figure here")
    args = parser.parse_args()
    songs = songs_in(args.media, "variant_figures")
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for song in songs:
            kind = kind_of(song)
            for seed in args.seeds:
                path = os.path.join(folder, f"{kind}{seed}.json")
                if not os.path.exists(path):
                    run([args.dancevo, "population", "new", "--seed", str(seed), "--kind", kind, "-o", path])
                motion = ["--motion", args.motion] if args.motion else []
                if args.reach is not None:
                    motion += ["--reach", str(args.reach)]
                if args.regions:
                    motion += ["--regions", args.regions]
                out = json.loads(run([args.dancevo, "eval-mutation", path, song, "--rounds", "1", "--json",
                                      *motion, "--power", *map(str, args.power)]))
                for p in out["powers"]:
                    rows.append({"song": os.path.basename(song), "seed": seed, "power": p["power"],
                                 "plain": p["ratio"], "shown": p["shown"]["ratio"],
                                 "gain": p["shown"]["sibling_gain"]})
            print(f"{os.path.basename(song)} done", file=sys.stderr, flush=True)
    if args.json:
        with open(args.json, "w") as out:
            json.dump(rows, out, indent=2)
    print("| song | power | plain ratio | shown ratio | shown siblings / plain siblings |")
    print("|---|---|---|---|---|")
    for song in sorted({r["song"] for r in rows}):
        for power in args.power:
            group = [r for r in rows if r["song"] == song and r["power"] == power]
            med = {key: statistics.median(r[key] for r in group) for key in ("plain", "shown", "gain")}
            print(f"| {song} | {power:.2f} | {med['plain']:.3f} | {med['shown']:.3f} | {med['gain']:.2f} |")


if __name__ == "__main__":
    main()
