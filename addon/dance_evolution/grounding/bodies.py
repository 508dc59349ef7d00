"""The five dancers' root motion: their body mesh at rest (the same for all five, rigs/body.py) goes to the
core once, then every breed grounds the generation's new dances in one call (GIL released). The dancer a
click keeps (mutated, crossed or grafted from) dances as it did, so its grounding is taken from the last
generation's (pure/remembered.py): a click grounds four dances, two rounds on a 2-core machine, not three."""

import numpy as np

from .. import core, rigs
from ..pure.remembered import LastResults

_grounders = {}  # the body mesh's rest coordinates (bytes) -> _core.Grounder
_last = LastResults()  # the last generation's grounded dances, found again by their danced angles


def body_points(rig):
    """(points (n, 3) float64 in the rig's rest space, the bone of each) of the dancer's body mesh."""
    body = next((child for child in rig.children if child.type == 'MESH' and child.vertex_groups), None)
    if body is None:
        raise ValueError(f"{rig.name} has no body mesh to stand on")
    mesh = body.data
    co = np.empty(3 * len(mesh.vertices), dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    names = {group.index: group.name for group in body.vertex_groups}
    bones = []
    for vertex in mesh.vertices:
        heaviest = max(vertex.groups, key=lambda g: g.weight, default=None)
        if heaviest is None:
            raise ValueError(f"{body.name}: vertex {vertex.index} moves with no bone")
        bones.append(names[heaviest.group])
    return co.reshape(-1, 3), bones


def _grounder(rig):
    mesh = next(child for child in rig.children if child.type == 'MESH' and child.vertex_groups).data
    co = np.empty(3 * len(mesh.vertices), dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    key = co.tobytes()
    grounder = _grounders.get(key)
    if grounder is None:
        points, bones = body_points(rig)
        grounder = core.require().Grounder.for_dancers(points, bones, floor=0.0)
        _grounders.clear()  # one body at a time
        _grounders[key] = grounder
    return grounder


def dancers_root_motion(dancer_rigs, degrees, fps):
    """(root bone name, planted (dancers, frames, 34), locations (dancers, frames, 3)) that put `degrees`
    (dancers, frames, 34) on the floor, the rigs' origin being the floor (rigs.dancer_location): the
    dances with their feet planted and the root bone's location keys."""
    if not dancer_rigs or any(not rigs.is_dancer(rig) for rig in dancer_rigs):
        raise ValueError("root motion for the dancers needs the dancer rigs")
    grounder = _grounder(dancer_rigs[0])
    planted, locations = _last.results((grounder, float(fps)), np.asarray(degrees, dtype=np.float64),
                                       lambda new: grounder.ground(new, fps))
    return grounder.root_bone, planted, locations


def forget_dances():
    """Ground every dance afresh from now on (the benchmarks time a click's grounding with and without)."""
    _last.forget()


def forget():
    _grounders.clear()
    _last.forget()
