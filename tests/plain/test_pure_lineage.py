"""pure/lineage.py: generations read from population files, the tree of branches, where Forward goes, and
the words the panel shows for each generation and dancer."""

import json
import os
import unittest

import plain
from pure import lineage

CORE_FILE = os.environ.get("DANCEVO_CORE", "")


def generation(parent, kind, pick=None, power=None, parents=((),) * 5, outputs=None):
    data = {"parent": parent, "breeding": kind, "pick": pick, "power": power,
            "dancers": [{"genome": {}, "parents": [{"generation": g, "slot": s} for g, s in p]} for p in parents]}
    if outputs is not None:
        data["outputs"] = list(outputs)
    return data


def mutation(parent, pick, power=0.5):
    return generation(parent, "mutation", pick, power, [[(parent, pick)]] * 5)


def population(generations, current):
    return {"current_generation": current, "generations": generations}


# 0 - 1 - 2 - 6        branch 1
#     |\
#     | 3 - 4          branch 2 (from 1)
#     |    \
#     |     8          branch 5 (from 3)
#     7                branch 4 (from 1)
# 0 - 5                branch 3 (from 0)
TREE = [generation(None, "random"), mutation(0, 2), mutation(1, 0), mutation(1, 4), mutation(3, 1),
        mutation(0, 3), mutation(2, 2), mutation(1, 1), mutation(3, 0)]


class TreeTests(unittest.TestCase):
    def setUp(self):
        self.tree = lineage.read(population(TREE, 4))

    def test_the_first_child_continues_a_branch_and_later_ones_fork(self):
        found = [(b.number, b.generations, b.fork, b.depth) for b in self.tree.branches]
        self.assertEqual(found, [(1, (0, 1, 2, 6), None, 0), (2, (3, 4), 1, 1), (3, (5,), 0, 1), (4, (7,), 1, 1),
                                 (5, (8,), 3, 2)])
        self.assertEqual(self.tree.branch_of(6).number, 1)
        self.assertEqual(self.tree.branch_of(8).number, 5)
        self.assertEqual(sorted(g for b in self.tree.branches for g in b.generations), list(range(len(TREE))))

    def test_the_tree_lists_each_branch_before_those_that_fork_from_it(self):
        self.assertEqual([b.number for b in self.tree.tree_order()], [1, 3, 2, 5, 4])

    def test_paths_and_ancestors(self):
        self.assertEqual(self.tree.path(8), [0, 1, 3, 8])
        self.assertEqual(self.tree.path(0), [0])
        self.assertTrue(self.tree.is_ancestor(1, 8))
        self.assertTrue(self.tree.is_ancestor(8, 8))
        self.assertFalse(self.tree.is_ancestor(2, 8))

    def test_forward_goes_towards_the_trail_else_to_the_newest_child(self):
        at = lambda current: lineage.Lineage(self.tree.generations, current)  # noqa: E731
        self.assertEqual(at(1).forward_target(), 7)               # the core's rule: the newest child
        self.assertEqual(at(1).forward_target(trail=4), 3)        # back on branch 2: forward along it
        self.assertEqual(at(1).forward_target(trail=6), 2)        # branch 1 as well
        self.assertEqual(at(0).forward_target(trail=8), 1)
        self.assertEqual(at(1).forward_target(trail=5), 7)        # the trail is on another line
        self.assertEqual(at(1).forward_target(trail=1), 7)
        self.assertEqual(at(1).forward_target(trail=99), 7)       # a trail from another population
        self.assertIsNone(at(6).forward_target(trail=6))

    def test_the_trail_stays_while_it_lies_ahead(self):
        self.assertEqual(lineage.next_trail(self.tree, 4, 1), 4)
        self.assertEqual(lineage.next_trail(self.tree, 4, 4), 4)
        self.assertEqual(lineage.next_trail(self.tree, 4, 5), 5)
        self.assertEqual(lineage.next_trail(self.tree, 4, 8), 8)
        self.assertEqual(lineage.next_trail(self.tree, None, 2), 2)
        self.assertEqual(lineage.next_trail(self.tree, 42, 2), 2)

    def test_a_child_or_a_move_without_reading_the_file_again(self):
        child = lineage.Generation(index=9, parent=3, kind="mutation", pick=0, power=0.5, outputs=(),
                                   parents=(((3, 0),),) * 5)
        grown = self.tree.with_child(child)
        self.assertEqual((len(grown), grown.current, grown.branch_of(9).number), (10, 9, 6))
        self.assertEqual(grown.generations[:9], self.tree.generations)
        self.assertEqual(self.tree.with_child(child, current=3).current, 3)
        self.assertEqual(self.tree.moved_to(2).current, 2)
        self.assertEqual(self.tree.moved_to(2).generations, self.tree.generations)
        with self.assertRaisesRegex(ValueError, "generation 8 cannot follow 9 generations"):
            self.tree.with_child(lineage.Generation(8, 3, "mutation", 0, 0.5, (), ()))
        with self.assertRaisesRegex(ValueError, "generation 9 was bred from 9, not an earlier one"):
            self.tree.with_child(lineage.Generation(9, 9, "mutation", 0, 0.5, (), ()))
        with self.assertRaisesRegex(ValueError, "current generation 12 is not one of the 9"):
            self.tree.moved_to(12)

    def test_branch_labels(self):
        labels = [lineage.branch_label(b) for b in self.tree.branches]
        self.assertEqual(labels[0], "Branch 1: 1–7")
        self.assertEqual(labels[1], "Branch 2: 4–5 (from 2)")
        self.assertEqual(labels[2], "Branch 3: 6 (from 1)")


class WordsTests(unittest.TestCase):
    def test_how_each_kind_was_bred(self):
        founders = generation(None, "founders", parents=[(), (), [(0, 0)], [(0, 1)], [(0, 0)]])
        graft = generation(0, "graft", 3, None, [[(0, s), (0, 3)] if s != 3 else [(0, 3)] for s in range(5)],
                           outputs=range(12, 24))
        cross = generation(0, "crossover", 1, None, [[(0, 1), (0, s)] if s != 1 else [(0, 1)] for s in range(5)])
        loaded = generation(0, "loaded", 4, None, [[(0, s)] for s in range(4)] + [[]])
        tree = lineage.read(population([founders, mutation(0, 2, 0.25), graft, cross, loaded], 0))
        self.assertEqual(lineage.how(tree[0]), "from saved dancers")
        self.assertEqual(lineage.how(tree[1]), "mutate dancer 3 (power 0.25)")
        self.assertEqual(lineage.how(tree[2], "arms"), "graft dancer 4's arms onto the others")
        self.assertEqual(lineage.how(tree[2]), "graft dancer 4's 12 channels onto the others")
        self.assertEqual(lineage.how(tree[3]), "cross dancer 2 with the others")
        self.assertEqual(lineage.how(tree[4]), "dancer 5 loaded from a file")
        self.assertEqual(lineage.how(lineage.read(population([generation(None, "random")], 0))[0]), "random dancers")
        self.assertEqual([lineage.origin(tree[0], s) for s in range(5)],
                         ["saved dancer", "saved dancer", "mutant of saved dancer 1", "mutant of saved dancer 2",
                          "mutant of saved dancer 1"])
        self.assertEqual([lineage.origin(tree[1], s) for s in range(5)],
                         ["mutant of 3", "mutant of 3", "kept", "mutant of 3", "mutant of 3"])
        self.assertEqual([lineage.origin(tree[2], s, "arms") for s in range(5)],
                         ["arms of 4", "arms of 4", "arms of 4", "kept", "arms of 4"])
        self.assertEqual([lineage.origin(tree[3], s) for s in range(5)],
                         ["child of 2 × 1", "kept", "child of 2 × 3", "child of 2 × 4", "child of 2 × 5"])
        self.assertEqual([lineage.origin(tree[4], s) for s in range(5)], ["unchanged"] * 4 + ["loaded from a file"])
        self.assertEqual([tree[g].kept for g in range(5)], [None, 2, 3, 1, None])
        self.assertEqual(tree[2].outputs, tuple(range(12, 24)))
        self.assertEqual(lineage.generation_label(tree, 1), "Generation 2: mutate dancer 3 (power 0.25)")
        # A mutation of some parts names them (population files from version 5).
        arms = generation(0, "mutation", 2, 0.5, [[(0, 2)]] * 5, outputs=range(12, 24))
        parts_tree = lineage.read(population([generation(None, "random"), arms], 1))
        self.assertEqual(lineage.how(parts_tree[1], "arms"), "mutate dancer 3's arms (power 0.50)")
        self.assertEqual([lineage.origin(parts_tree[1], s, "arms") for s in range(5)],
                         ["mutant of 3 (arms)", "mutant of 3 (arms)", "kept", "mutant of 3 (arms)",
                          "mutant of 3 (arms)"])
        self.assertEqual(lineage.generation_description(tree, 1), "Branch 1, bred from generation 1")
        self.assertEqual(lineage.generation_description(tree, 0), "Branch 1, the first")


class FileTests(unittest.TestCase):
    def read_file(self, name):
        path = os.path.join(plain.REPOSITORY, "tests", "data", "neat", name)
        with open(path, encoding="utf-8") as f:
            return lineage.read(json.load(f), name)

    def test_the_committed_populations_of_every_version(self):
        for name in ("midi_population.json", "midi_population_v1.json", "midi_population_v3.json"):
            with self.subTest(name=name):
                tree = self.read_file(name)
                self.assertEqual([(g.parent, g.kind, g.pick) for g in tree.generations],
                                 [(None, "random", None), (0, "mutation", 1), (1, "crossover", 3),
                                  (1, "mutation", 0)])
                self.assertEqual(tree.current, 3)
                self.assertEqual([b.generations for b in tree.branches], [(0, 1, 2), (3,)])
                self.assertEqual(tree[2].parents[0], ((1, 3), (1, 0)))

    def test_a_broken_file_is_named(self):
        with self.assertRaisesRegex(ValueError, "pop.json: cannot read its generations .*generations"):
            lineage.read({"current_generation": 0}, "pop.json")
        with self.assertRaisesRegex(ValueError, "pop.json: cannot read .*unknown breeding 'cloned'"):
            lineage.read(population([generation(None, "cloned")], 0), "pop.json")
        with self.assertRaisesRegex(ValueError, "pop.json: generation 1 was bred from 1, not an earlier one"):
            lineage.read(population([generation(None, "random"), mutation(1, 0)], 0), "pop.json")
        with self.assertRaisesRegex(ValueError, "pop.json: current generation 2 is not one of the 1"):
            lineage.read(population([generation(None, "random")], 2), "pop.json")


@unittest.skipUnless(CORE_FILE, "needs the compiled core (DANCEVO_CORE)")
class CoreTests(unittest.TestCase):
    def test_the_lineage_of_a_bred_population_is_the_cores(self):
        import core
        _core, problem = core.diagnose(os.path.dirname(CORE_FILE))
        self.assertIsNone(problem)
        population = _core.Population.new_random(3)
        population.mutate(1, 0.4)
        population.crossover(3)
        population.back()
        population.graft(0, "arms")
        population.go_to(0)
        population.mutate(4, parts="legs")
        tree = lineage.read(json.loads(population.to_json()))
        self.assertEqual(tree.current, population.generation)
        self.assertEqual([(g.kind, g.pick) for g in tree.generations],
                         [("random", None), ("mutation", 1), ("crossover", 3), ("graft", 0), ("mutation", 4)])
        self.assertEqual(tree[3].outputs, tuple(range(12, 24)))
        for g in range(population.generation_count):
            population.go_to(g)
            self.assertEqual(tree[g].parent, population.parent_generation, g)
            self.assertEqual([tuple(d["parents"]) for d in population.summary()], list(tree[g].parents), g)
        self.assertEqual([b.generations for b in tree.branches], [(0, 1, 2), (3,), (4,)])
        self.assertEqual([b.fork for b in tree.branches], [None, 1, 0])


if __name__ == "__main__":
    unittest.main()
