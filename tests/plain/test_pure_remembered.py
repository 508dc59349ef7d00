"""pure/remembered.py: a batch's results found again by their inputs (the dancer a breed click keeps is
not grounded again), and only then."""

import unittest

import numpy as np

import plain  # noqa: F401
from pure.remembered import LastResults


class Counting:
    """A stand-in for the grounding: each row's results from the row alone, and every row it was given."""

    def __init__(self):
        self.given = []

    def __call__(self, rows):
        self.given.extend(row.copy() for row in rows)
        return rows * 2.0, rows.sum(axis=-1, keepdims=True)


def dances(seed, count=5, frames=300, channels=34):
    return np.random.default_rng(seed).normal(size=(count, frames, channels))


class LastResultsTests(unittest.TestCase):
    def setUp(self):
        self.memory, self.compute = LastResults(), Counting()

    def check_results(self, rows, results):
        doubled, sums = results
        np.testing.assert_array_equal(doubled, rows * 2.0)
        np.testing.assert_array_equal(sums, rows.sum(axis=-1, keepdims=True))

    def test_a_kept_row_is_not_computed_again_and_gives_the_same_results(self):
        first = dances(1)
        self.check_results(first, self.memory.results("key", first, self.compute))
        self.assertEqual(len(self.compute.given), 5)
        bred = dances(2)
        bred[3] = first[1]  # the kept dancer, now in another place
        self.check_results(bred, self.memory.results("key", bred, self.compute))
        self.assertEqual(len(self.compute.given), 9, "four new rows computed, the kept one not")
        for row in self.compute.given[5:]:
            self.assertFalse(np.array_equal(row, first[1]))

    def test_one_changed_value_is_computed_again(self):
        first = dances(3)
        self.memory.results("key", first, self.compute)
        changed = first.copy()
        changed[2, 150, 7] = np.nextafter(changed[2, 150, 7], np.inf)  # one bit, off the sampled stride
        self.check_results(changed, self.memory.results("key", changed, self.compute))
        self.assertEqual(len(self.compute.given), 6)
        np.testing.assert_array_equal(self.compute.given[-1], changed[2])

    def test_another_key_or_shape_computes_every_row(self):
        first = dances(4)
        self.memory.results(("grounder", 30.0), first, self.compute)
        self.memory.results(("grounder", 24.0), first, self.compute)
        self.assertEqual(len(self.compute.given), 10)
        shorter = np.ascontiguousarray(first[:, :200])
        self.check_results(shorter, self.memory.results(("grounder", 24.0), shorter, self.compute))
        self.assertEqual(len(self.compute.given), 15)

    def test_all_rows_remembered_computes_nothing(self):
        first = dances(5)
        self.memory.results("key", first, self.compute)
        reordered = np.ascontiguousarray(first[::-1])
        self.check_results(reordered, self.memory.results("key", reordered, self.compute))
        self.assertEqual(len(self.compute.given), 5)

    def test_changing_what_it_returned_or_was_given_leaves_the_memory_alone(self):
        first = dances(6)
        doubled, _ = self.memory.results("key", first, self.compute)
        expected = first[0] * 2.0
        doubled[:] = 0.0
        kept = first[0].copy()
        first[:] = 1.0  # the caller's buffer, reused for the next performance
        again = np.stack([kept, dances(7, count=1)[0]])
        np.testing.assert_array_equal(self.memory.results("key", again, self.compute)[0][0], expected)
        self.assertEqual(len(self.compute.given), 6)

    def test_forget_and_a_wrong_compute(self):
        first = dances(8)
        self.memory.results("key", first, self.compute)
        self.memory.forget()
        self.memory.results("key", first, self.compute)
        self.assertEqual(len(self.compute.given), 10)
        with self.assertRaisesRegex(ValueError, "rows for 5 dances"):
            LastResults().results("key", dances(9), lambda rows: (rows[:2],))

    def test_no_rows(self):
        doubled, sums = self.memory.results("key", np.empty((0, 10, 34)), self.compute)
        self.assertEqual((doubled.shape, sums.shape), ((0, 10, 34), (0, 10, 1)))


if __name__ == "__main__":
    unittest.main()
