"""The figures of issue 11 for `paper` against `musical`, on every song in ../shared/media.

    python3 tests/bench/dance_figures.py [--dancevo build/cpp/cli/dancevo] [--media ../shared/media]
                                         [--seed 2024] [--plain] [--json OUT.json]

For each song it breeds the dancers an animator has after a minute with it: a new population of the
song's kind (--seed), then four mutations at power 0.6 keeping dancers 1, 2, 3 and 4 in turn, each
showing the four variants worth looking at on that song as a click in the add-on does (`population
mutate --song`; --plain: four plain mutants, as before issue 16's choice). Each
song is danced twice per model with `dancevo eval-dance --motion MODEL`: once as it is (loudness r,
beat modulation and its control, mean speed, variety) and, for audio songs, once with 20 s of digital
silence spliced in at a third of its length (the silence ratio). Beats come from the song's truth CSV
when there is one (NAME.truth.csv; the renders share their MIDI file's), else from the tracker. Every
figure is the median over the five dancers; variety is the population's. Prints a Markdown table.
"""

import json
import os
import statistics
import sys
import tempfile

from media_figures import kind_of, parser_for, run, songs_in

FIGURES = ("silence_ratio", "loudness_r", "beat_modulation", "beat_control", "mean_speed")


def breed(dancevo, kind, seed, folder, song, plain):
    path = os.path.join(folder, os.path.basename(song) + ".json")
    run([dancevo, "population", "new", "--seed", str(seed), "--kind", kind, "-o", path])
    chosen = [] if plain else ["--song", song]
    for pick in (1, 2, 3, 4):
        run([dancevo, "population", "mutate", path, "--pick", str(pick), "--power", "0.6", *chosen,
             "-o", path])
    return path


def truth_of(media, song):
    stem = os.path.basename(song).split(".")[0]
    truth = os.path.join(media, stem + ".truth.csv")
    return truth if os.path.exists(truth) else None


def seconds_of(dancevo, song):
    out = run([dancevo, "beats", song])
    return float(out.rsplit("over", 1)[1].split("s")[0])


def median(rows, key):
    values = [r[key] for r in rows if r.get(key) is not None]
    return statistics.median(values) if values else None


def figures(dancevo, population, song, model, truth, silence_at=None):
    args = [dancevo, "eval-dance", population, song, "--motion", model, "--json"]
    if truth:
        args += ["--truth", truth]
    if silence_at is not None:
        args += ["--silence-at", f"{silence_at:.1f}", "--silence-seconds", "20"]
    result = json.loads(run(args))
    row = {key: median(result["dancers"], key) for key in FIGURES}
    row["variety"] = result["variety"]
    row["beats"] = result["beat_source"]
    return row


def main():
    parser = parser_for(__doc__)
    parser.add_argument("--seed", type=int, default=2024)
    parser.add_argument("--plain", action="store_true", help="breed with plain mutants")
    parser.add_argument("--json", help="also write every figure here")
    args = parser.parse_args()
    songs = songs_in(args.media, "dance_figures")
    table = []
    with tempfile.TemporaryDirectory() as folder:
        for song in songs:
            kind = kind_of(song)
            population = breed(args.dancevo, kind, args.seed, folder, song, args.plain)
            truth = truth_of(args.media, song)
            for model in ("paper", "musical"):
                row = figures(args.dancevo, population, song, model, truth)
                if kind == "audio":
                    third = seconds_of(args.dancevo, song) / 3
                    row["silence_ratio"] = figures(args.dancevo, population, song, model, truth,
                                                   third)["silence_ratio"]
                row.update(song=os.path.basename(song), model=model)
                table.append(row)
                print(f"{row['song']} {model} done", file=sys.stderr, flush=True)
    if args.json:
        with open(args.json, "w") as out:
            json.dump(table, out, indent=2)

    def cell(value, digits=2):
        return "n/a" if value is None else f"{value:.{digits}f}"

    print("| song | model | silence ratio | loudness r | beat modulation | its control | mean speed (deg/s) "
          "| variety (deg) | beats |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['song']} | {r['model']} | {cell(r['silence_ratio'], 3)} | {cell(r['loudness_r'])} | "
              f"{cell(r['beat_modulation'])} | {cell(r['beat_control'], 3)} | {cell(r['mean_speed'], 0)} | "
              f"{cell(r['variety'], 1)} | {r['beats']} |")


if __name__ == "__main__":
    main()
