"""The results of the last batch call, found again by their inputs: a breed click keeps one of the five
dancers (the one mutated, crossed or grafted from), so its dance is the same to the bit as in the last
generation, and its grounding (the dearest step of a click) need not be done again. The core is
deterministic on every processor (same_on_every_processor_test.cpp), so equal inputs give equal results.

    memory = LastResults()
    planted, locations = memory.results(key, dances, compute)

`dances` is an array of rows (one per dancer); `compute(rows)` computes the missing ones in one call (a
contiguous array of those rows) and returns a tuple of arrays, each with one row per row given. A row is
taken from the memory only when `key` (what else the results depend on: the grounder, the frame rate) is
the last call's and the row is equal, value for value, to one of the last call's rows.
Only the last call is kept: a 4-minute dance and its results are about 4 MB a dancer.
"""

import numpy as np

_SAMPLE = 4099  # a stride through a row: unequal rows almost always differ there (a cheap first look)


class LastResults:
    def __init__(self):
        self.forget()

    def forget(self):
        self._key = None
        self._rows = []     # the last call's input rows (copies)
        self._outputs = []  # per row: a tuple of its result rows (copies)

    def _find(self, key, row):
        if key != self._key:
            return None
        sample = row.reshape(-1)[::_SAMPLE]
        for kept, outputs in zip(self._rows, self._outputs):
            if (kept.shape == row.shape and np.array_equal(kept.reshape(-1)[::_SAMPLE], sample)
                    and np.array_equal(kept, row)):
                return outputs
        return None

    def results(self, key, dances, compute):
        """A tuple of arrays, one row per row of `dances`: the remembered rows where the last call had the
        same row under the same key, `compute` of the others (called once, not at all when none is missing)."""
        dances = np.asarray(dances)
        if len(dances) == 0:
            return tuple(compute(np.ascontiguousarray(dances)))
        found = [self._find(key, row) for row in dances]
        missing = [index for index, outputs in enumerate(found) if outputs is None]
        if missing:
            computed = tuple(np.asarray(result) for result in compute(np.ascontiguousarray(dances[missing])))
            for result in computed:
                if result.shape[:1] != (len(missing),):
                    raise ValueError(f"compute gave {result.shape[:1]} rows for {len(missing)} dances")
            for place, index in enumerate(missing):
                found[index] = tuple(result[place] for result in computed)
        # Every row's results stacked anew: the caller's arrays and the memory's never share values.
        combined = tuple(np.stack([outputs[k] for outputs in found]) for k in range(len(found[0])))
        self._key = key
        self._rows = [row.copy() for row in dances]
        self._outputs = [tuple(out[index].copy() for out in combined) for index in range(len(dances))]
        return combined
