"""The lineage at a glance: how each generation was bred, where each dancer came from, and the tree of
branches, read from a population file (cpp/formats/FILE_FORMATS.md, "Population file").

Generations are numbered 0.. here, in creation order, as in the file and in _core; the panel shows them
from 1. Each generation but the first was bred from an earlier one (its parent), so they form a tree.

Branches: a generation's first child (the oldest) continues its branch; every later child starts a new
branch, which forks from that generation. Branch 1 starts at the first generation; the others are
numbered in the order their first generations were bred.

Walking: Back goes to the parent. Forward goes towards the trail, the generation you came back from (or
jumped to, or bred last), when it lies ahead on this line; elsewhere to the newest child, as the core's
forward() does. So Back, Back, Forward, Forward returns to where you were, on any branch.

A graft records the outputs it gave, and a mutation of some body parts the outputs it changed (population
files from version 5; older ones name none): both say which parts they are.
"""

from dataclasses import dataclass

KINDS = ("random", "founders", "mutation", "crossover", "loaded", "graft")
BRED_FROM_PICK = ("mutation", "crossover", "graft")  # the pick is kept, a copy of its parent


@dataclass(frozen=True)
class Generation:
    index: int
    parent: object            # int, or None for the first
    kind: str                 # one of KINDS
    pick: object              # the slot (0..4) picked in the parent, or None
    power: object             # the mutation power used, or None
    outputs: tuple            # a graft's grafted outputs; () otherwise
    parents: tuple            # per dancer: ((generation, slot), ...), () for a founder or a random dancer

    @property
    def kept(self):
        """The slot of the dancer kept from the parent (the pick of a mutation, cross-over or graft), or
        None (a first generation; a load keeps four and puts a new dancer in the pick's slot)."""
        return self.pick if self.kind in BRED_FROM_PICK else None


@dataclass(frozen=True)
class Branch:
    number: int               # 1..
    generations: tuple        # along the branch, parent first
    fork: object              # the generation it grew from (on another branch), or None for branch 1
    depth: int                # forks between it and branch 1

    @property
    def tip(self):
        return self.generations[-1]


class Lineage:
    """Every generation of a population and the current one; the tree's questions answered."""

    def __init__(self, generations, current):
        self.generations = tuple(generations)
        if not self.generations:
            raise ValueError("population has no generations")
        if not 0 <= current < len(self.generations):
            raise ValueError(f"current generation {current} is not one of the {len(self.generations)}")
        self.current = current
        self.children = {g.index: [] for g in self.generations}
        for g in self.generations:
            if g.parent is not None:
                self.children[g.parent].append(g.index)
        self.branches = _branches(self.generations, self.children)
        self._branch_of = {g: b for b in self.branches for g in b.generations}

    def __len__(self):
        return len(self.generations)

    def __getitem__(self, index):
        return self.generations[index]

    def branch_of(self, index):
        return self._branch_of[index]

    def path(self, index):
        """The generations from the first to `index`, both included."""
        path = [index]
        while self.generations[path[-1]].parent is not None:
            path.append(self.generations[path[-1]].parent)
        return path[::-1]

    def is_ancestor(self, ancestor, index):
        """True if `ancestor` is `index` or one of the generations it was bred from."""
        while index is not None:
            if index == ancestor:
                return True
            index = self.generations[index].parent
        return False

    def forward_target(self, trail=None):
        """Where Forward goes from the current generation: towards `trail` when it lies ahead, else to
        the newest child; None at a tip."""
        here = self.current
        if trail is not None and 0 <= trail < len(self) and trail != here and self.is_ancestor(here, trail):
            path = self.path(trail)
            return path[path.index(here) + 1]
        children = self.children[here]
        return max(children) if children else None

    def moved_to(self, current):
        """The same generations with another current one (Back, Forward, a jump)."""
        return Lineage(self.generations, current)

    def with_child(self, generation, current=None):
        """These generations and one more, bred just now (generation.index is the next number), current
        unless said otherwise: a breed followed without reading the file again (state/lineage.py)."""
        if generation.index != len(self.generations):
            raise ValueError(f"generation {generation.index} cannot follow {len(self.generations)} generations")
        if generation.parent is None or not 0 <= generation.parent < generation.index:
            raise ValueError(f"generation {generation.index} was bred from {generation.parent}, not an earlier one")
        return Lineage(self.generations + (generation,), generation.index if current is None else current)

    def tree_order(self):
        """The branches top to bottom as a tree: each followed by those that fork from it, in the order
        of their forks along it (deepest first in time order)."""
        forks = {}
        for branch in self.branches[1:]:
            forks.setdefault(self.branch_of(branch.fork).number, []).append(branch)
        ordered = []

        def visit(branch):
            ordered.append(branch)
            place = {g: i for i, g in enumerate(branch.generations)}
            for child in sorted(forks.get(branch.number, []), key=lambda b: (place[b.fork], b.generations[0])):
                visit(child)

        visit(self.branches[0])
        return ordered


def next_trail(lineage, trail, destination):
    """The trail after moving to (or breeding) `destination`: kept while it lies ahead of or at the
    destination, else the destination itself."""
    if trail is not None and 0 <= trail < len(lineage) and lineage.is_ancestor(destination, trail):
        return trail
    return destination


def _branches(generations, children):
    starts = [(0, None)]  # (first generation, fork)
    found = []
    while starts:
        first, fork = starts.pop(0)
        chain = [first]
        while children[chain[-1]]:
            kids = sorted(children[chain[-1]])
            starts.extend((kid, chain[-1]) for kid in kids[1:])
            chain.append(kids[0])
        found.append((first, fork, tuple(chain)))
    found.sort()
    branches, number_of = [], {}
    for number, (first, fork, chain) in enumerate(found, start=1):
        depth = 0 if fork is None else branches[number_of[fork] - 1].depth + 1
        branch = Branch(number, chain, fork, depth)
        branches.append(branch)
        number_of.update({g: number for g in chain})
    return tuple(branches)


def read(data, name="the population"):
    """The Lineage of a population file's parsed JSON (a dict). ValueError naming `name` and the
    problem when it is not a population file's shape."""
    try:
        generations = [_generation(i, g) for i, g in enumerate(data["generations"])]
        current = data["current_generation"]
    except (KeyError, TypeError, ValueError) as error:
        raise ValueError(f"{name}: cannot read its generations ({error})") from error
    for g in generations:
        if g.parent is not None and not 0 <= g.parent < g.index:
            raise ValueError(f"{name}: generation {g.index} was bred from {g.parent}, not an earlier one")
    try:
        return Lineage(generations, current)
    except ValueError as error:
        raise ValueError(f"{name}: {error}") from error


def _generation(index, data):
    kind = data["breeding"]
    if kind not in KINDS:
        raise ValueError(f"generation {index}: unknown breeding {kind!r}")
    parents = tuple(tuple((int(p["generation"]), int(p["slot"])) for p in dancer["parents"])
                    for dancer in data["dancers"])
    return Generation(index=index, parent=data["parent"], kind=kind, pick=data["pick"], power=data["power"],
                      outputs=tuple(data.get("outputs", ())), parents=parents)


# -- words for the panel ---------------------------------------------------------------------------

def how(generation, grafted=None):
    """How a generation was bred, in a few words ("mutate dancer 3's arms (power 0.50)"). grafted: the
    parts of a graft or parts-mutation in words ("arms"), or None (then its outputs are counted)."""
    kind, pick = generation.kind, generation.pick
    if kind == "random":
        return "random dancers"
    if kind == "founders":
        return "from saved dancers"
    if kind == "mutation":
        power = f" (power {generation.power:.2f})" if generation.power is not None else ""
        parts = f"'s {_grafted(generation, grafted)}" if generation.outputs else ""
        return f"mutate dancer {pick + 1}{parts}{power}"
    if kind == "crossover":
        return f"cross dancer {pick + 1} with the others"
    if kind == "graft":
        return f"graft dancer {pick + 1}'s {_grafted(generation, grafted)} onto the others"
    return f"dancer {pick + 1} loaded from a file"


def origin(generation, slot, grafted=None):
    """Where dancer `slot` (0..4) of a generation came from and how, in a few words ("mutant of 3",
    "kept", "graft: arms of 4")."""
    kind, pick = generation.kind, generation.pick
    parents = generation.parents[slot]
    if kind == "random":
        return "random"
    if kind == "founders":
        return "saved dancer" if not parents else f"mutant of saved dancer {parents[0][1] + 1}"
    if kind == "loaded":
        return "loaded from a file" if slot == pick else "unchanged"
    if slot == pick:
        return "kept"
    if kind == "mutation":
        parts = f" ({_grafted(generation, grafted)})" if generation.outputs else ""
        return f"mutant of {pick + 1}{parts}"
    if kind == "crossover":
        return "child of " + " × ".join(str(s + 1) for _g, s in parents)
    return f"{_grafted(generation, grafted)} of {pick + 1}"


def _grafted(generation, grafted):
    if grafted:
        return grafted
    count = len(generation.outputs)
    return f"{count} channel{'s' if count != 1 else ''}"


def generation_label(lineage, index, grafted=None):
    """One generation as a menu lists it: "Generation 7: mutate dancer 3 (power 0.50)"."""
    return f"Generation {index + 1}: {how(lineage[index], grafted)}"


def generation_description(lineage, index):
    generation = lineage[index]
    branch = lineage.branch_of(index)
    bred = f"bred from generation {generation.parent + 1}" if generation.parent is not None else "the first"
    return f"Branch {branch.number}, {bred}"


def branch_label(branch):
    """"Branch 2: 4–9 (from 3)": its first and newest generations, and where it forks."""
    first, last = branch.generations[0] + 1, branch.tip + 1
    span = f"{first}" if first == last else f"{first}–{last}"
    fork = f" (from {branch.fork + 1})" if branch.fork is not None else ""
    return f"Branch {branch.number}: {span}{fork}"
