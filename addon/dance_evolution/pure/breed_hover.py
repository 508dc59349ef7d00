"""What the viewport's breeding tool (operators/breed_tool.py) shows as the mouse moves, without Blender:
which dancer's drawn box holds the mouse, the hover state, and the words of the header, the status bar
and the highlight, which say what a click changes (`parts`: the body parts chosen in the Breed panel, as
its property holds them). With some parts chosen (not the whole body), Ctrl+click grafts them: the words
say so only then (body_parts.can_graft)."""

from .body_parts import WHOLE_BODY, can_graft, describe

# What a click does: the name of the breeding operator it calls (dancevo.<name>).
MUTATE, GRAFT, CROSS_OVER = "mutate", "graft", "crossover"

PICK_MARGIN_PX = 6       # room around a dancer's projected bounds that still counts as that dancer


def dancer_in_boxes(mouse, boxes, margin=PICK_MARGIN_PX):
    """The dancer whose box (xmin, ymin, xmax, ymax), grown by `margin`, holds `mouse` (x, y); where the
    boxes of neighbours overlap, the one whose centre is nearest across. boxes: {number: box or None}
    (None: not in view). None when no box holds the mouse."""
    best, best_distance = None, None
    for number, box in sorted(boxes.items()):
        if box is None:
            continue
        xmin, ymin, xmax, ymax = box
        if xmin - margin <= mouse[0] <= xmax + margin and ymin - margin <= mouse[1] <= ymax + margin:
            distance = abs(mouse[0] - 0.5 * (xmin + xmax))
            if best_distance is None or distance < best_distance:
                best, best_distance = number, distance
    return best


class Hover:
    """The dancer under the mouse (None: none). move() says whether the header and the highlight must
    be drawn again, so that a mouse moving over one dancer redraws nothing."""

    def __init__(self):
        self.number = None

    def move(self, number):
        changed = number != self.number
        self.number = number
        return changed


def _mutate_words(words):
    return "mutate" if words == WHOLE_BODY else f"mutate its {words}"


def header(number, parts):
    """The 3D View's header while the tool runs: what a click does, to the dancer under the mouse."""
    words = describe(parts)
    if number is None:
        graft = "  ·  Ctrl+click: graft" if can_graft(parts) else ""
        return (f"Breeding ({words}): point at a dancer  ·  click: mutate{graft}  ·  right-click: cross over  ·  "
                "Esc: done")
    graft = f"  ·  Ctrl+click: give the others its {words}" if can_graft(parts) else ""
    return (f"Dancer {number}  ·  click: {_mutate_words(words)} (the others become its mutants){graft}  ·  "
            "right-click: cross it over with the others  ·  Esc: done")


def status(parts):
    """The status bar while the tool runs."""
    words = describe(parts)
    changed = "" if words == WHOLE_BODY else f" (only the {words} change)"
    graft = f"  ·  Ctrl+click a dancer: graft its {words} onto the others" if can_graft(parts) else ""
    return (f"Click a dancer: mutate{changed}{graft}  ·  Right-click a dancer: cross over  ·  "
            "Esc or right-click on empty space: leave  ·  Middle mouse / wheel: look around")


def highlight_lines(number, parts):
    """The lines written under the highlighted dancer."""
    words = describe(parts)
    graft = [f"Ctrl+click: graft its {words}"] if can_graft(parts) else []
    return [f"Dancer {number}", f"click: {_mutate_words(words)}", *graft, "right-click: cross over"]


def bred(number, how, parts):
    """The report after a click bred: how (MUTATE, GRAFT or CROSS_OVER) with the panel's parts."""
    words = describe(parts)
    if how == MUTATE:
        changed = "" if words == WHOLE_BODY else f" ({words})"
        return f"Dancer {number} mutated{changed}: the other four are new"
    if how == GRAFT:
        return f"Dancer {number} grafted: the other four took its {words}"
    return f"Dancer {number} crossed over: the other four are new"
