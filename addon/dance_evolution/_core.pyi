"""Type stub of dance_evolution._core, the compiled core (cpp/bindings/).

Dancers are numbered 0 to 4 here; the add-on shows 1 to 5.
"""
from typing import Any, Callable, Dict, List, Optional
import numpy as np

__version__: str
ABI_VERSION: int

class InputError(ValueError):
    """Bad input: a song, a dancer or a population file. Names the file and the problem."""
    file: str
    problem: str

class BandLayout: paper: "BandLayout"; log: "BandLayout"
class Window: rectangular: "Window"; hann: "Window"
class Novelty: energy_ratio: "Novelty"; log_flux: "Novelty"

class HearingParams:
    preset: str
    bands: BandLayout
    window: Window
    novelty: Novelty
    alpha: float
    beta: float
    gamma: float
    history: int
    quiet_below_db: float
    def validate(self) -> None: ...

def hearing_preset(name: str) -> HearingParams: ...

class Song:
    inputs: np.ndarray        # float32 (steps, 16 audio | 4 MIDI), read-only, in [0, 1]
    energy: np.ndarray        # float32 (steps, 16) with traces=True, else (0, 16)
    ratio: np.ndarray
    sigmoid: np.ndarray
    kind: str                 # "audio" | "midi"
    step_seconds: float       # 1024 / 44100
    steps: int
    seconds: float
    names: list[str]
    description: str
    beats: np.ndarray         # float64 beat times in seconds (tracked for audio, quarter notes for MIDI)
    beat_source: str          # "tracked" | "midi" | "none"
    levels: np.ndarray        # float32 (steps,): each step's loudness, 10 log10(mean square) dB

def listen(path: str, hearing: HearingParams = ..., progress: Optional[Callable[[float], bool]] = None,
           traces: bool = False) -> Song: ...

class Population:
    kind: str
    generation: int
    generation_count: int
    parent_generation: Optional[int]
    child_generation: Optional[int]
    hearing: HearingParams
    motion: str               # "musical" | "paper": how the dancers move (older files: paper)
    grounded: bool            # feet on the floor
    song: str                 # a JSON object's text, kept with the population
    @staticmethod
    def new_random(seed: int, kind: str = "audio", hearing: HearingParams = ..., motion: str = "musical",
                   grounded: Optional[bool] = None) -> "Population": ...
    @staticmethod
    def from_dancers(seed: int, dancers: list[str], names: list[str] = ...) -> "Population": ...
    @staticmethod
    def from_json(text: str, name: str = "<memory>") -> "Population": ...
    def to_json(self) -> str: ...
    def lineage(self) -> List[Dict[str, Any]]: ...   # per generation: generation, parent, breeding, pick, power, parts, outputs, children
    def mutate(self, dancer: int, power: Optional[float] = None, parts: Optional[str] = None,
               song: Optional[Song] = None) -> None: ...   # parts: "arms,legs"; song: the four most different of 24
    def graft(self, dancer: int, parts: str) -> None: ...   # the others take dancer's parts
    def crossover(self, dancer: int) -> None: ...
    def load_dancer(self, dancer: int, text: str, name: str = "<memory>") -> None: ...
    def check_song(self, song_kind: str, song_name: str) -> None: ...   # InputError naming song_name
    def go_to(self, generation: int) -> None: ...
    def back(self) -> bool: ...
    def forward(self) -> bool: ...
    def dancer_json(self, dancer: int, name: str) -> str: ...
    def summary(self) -> list[dict]: ...

class DancerFile:
    """A dancer file as check_dancer read it."""
    kind: str                 # "audio" | "midi": the kind of song it hears
    hearing: HearingParams    # how it hears audio songs (InputError naming the file when bad)
    motion: str               # "musical" | "paper": how it moves (older files: paper)
    grounded: bool
    inputs: int
    outputs: int
    channel_map: str          # the body its outputs drive, e.g. "humanoid-34"
    name: str                 # the dancer's own name (metadata)
    file: str                 # the name check_dancer was given, as errors name it

def check_dancer(text: str, name: str = "<memory>", population: Optional[Population] = None,
                 song_kind: Optional[str] = None, song_name: str = "the song") -> DancerFile: ...
    # Does this dancer file fit: the population's dancers when given (kind of song, input and output counts),
    # else a standard dancer of its kind; with song_kind, a song of that kind. Raises InputError naming `name`.

CHANNEL_COUNT: int            # the body's channels (34): the last axis of every dance array
SNAP_SPEED_CHANGE: float      # m/s: a point's velocity changing more from one frame to the next snaps
def channel_map_json() -> str: ...
def part_channels(parts: str) -> List[int]: ...   # "arms,leg.L" -> its channels, ascending
def part_names(channels: List[int]) -> str: ...   # the inverse: "arms", "all", "" 

class Choreographer:
    def __init__(self) -> None: ...
    def frames(self, song: Song, fps: float) -> int: ...
    def perform(self, population: Population, song: Song, fps: float,
                out: Optional[np.ndarray] = None) -> np.ndarray: ...   # float64 (5, frames, 34) degrees
    def perform_dancer(self, dancer_json: str, song: Song, fps: float) -> np.ndarray: ...  # (frames, 34)

# Pictures (cpp/figures, cpp/bindings/figure_bindings.cpp): uint8 RGBA arrays (height, width, 4),
# rows top to bottom. The stretch is in seconds (None: the song's start / end; an end past the song's
# is cut); a stretch outside the song, or an audio Song heard without traces=True, raises ValueError.
def figure2(song: Song, from_seconds: Optional[float] = None, to_seconds: Optional[float] = None,
            hearing: HearingParams = ..., title: str = "") -> np.ndarray: ...   # the paper's Figure 2
def figure2_png(song: Song, from_seconds: Optional[float] = None, to_seconds: Optional[float] = None,
                hearing: HearingParams = ..., title: str = "") -> bytes: ...
def dance_figure(song: Song, dances: np.ndarray, fps: float, names: list[str],
                 from_seconds: Optional[float] = None, to_seconds: Optional[float] = None,
                 title: str = "") -> np.ndarray: ...   # loudness, beats, each dancer's joint speed
def draw_label(text: str, width: int, height: int) -> np.ndarray: ...   # white text on near-black
def encode_png(rgba: np.ndarray) -> bytes: ...

# Baking onto other rigs (cpp/motion/bone_map*, retarget*; cpp/bindings/retarget_bindings.cpp).
# Bone maps are "dancevo-bone-map" JSON texts, version 1 or 2 (cpp/motion/BONE_MAPS.md).
def bone_map_preset_names() -> list[str]: ...
def bone_map_preset_json(name: str) -> str: ...
def check_bone_map(text: str, source: str = "<memory>") -> str: ...        # normalised JSON text

class BoneMap:                 # a map parsed and checked once (InputError naming source)
    def __init__(self, text: str, source: str = "<memory>") -> None: ...
    name: str
    source: str
    target_bones: list[str]    # each once, in retarget()'s order
    json: str                  # normalised JSON text

def retarget(bone_map: BoneMap, source: str, degrees: np.ndarray, rests: np.ndarray,
             ancestors: np.ndarray, facing_degrees: float = 0.0) -> np.ndarray: ...
    # (frames,34),(bones,3,3),(bones,) -> (frames,bones,4); facing: the target's forward, CCW about +Z from -Y
def bake_keys(quaternions: np.ndarray, modes: list[str], frames: np.ndarray,
              tolerance: float = 0.0) -> list[tuple[np.ndarray, np.ndarray]]: ...
    # (frames,bones,4), a mode per bone, int64 frames that may be keyed -> per bone (kept int64, values (k,3|4))
def quaternions_to_mode(quaternions: np.ndarray, mode: str) -> np.ndarray: ...  # (frames,4) -> (frames,3|4)
def simplify_keys(samples: np.ndarray, quaternion: bool, tolerance: float,
                  order: str = "") -> np.ndarray: ...  # int64 frames; order: an Euler mode's, for its rotation

# Grounding: root motion on the floor (cpp/grounding/GROUNDING.md; cpp/bindings/grounding_bindings.cpp).
def bone_map_root_motion(text: str, source: str = "<memory>") -> dict: ...
    # {"bone": str, "left_foot": [(bone, follows)], "right_foot": [...]}; follows "" = the bone itself

class Grounder:
    root_bone: str            # the bone whose location the root motion keys
    floor: float              # metres, world
    @staticmethod
    def for_dancers(points: np.ndarray, point_bones: list[str], floor: float = 0.0) -> "Grounder": ...
        # the body mesh at rest (n, 3) in the rig's space, each vertex's bone
    @staticmethod
    def for_rig(bone_map_json: str, source: str, names: list[str], parents: np.ndarray, heads: np.ndarray,
                tails: np.ndarray, rests: np.ndarray, scale: float = 1.0,
                facing_degrees: float = 0.0) -> "Grounder": ...
        # every bone: parents (bones,) int, -1 a root; heads, tails (bones, 3), rests (bones, 3, 3) in the world
    def ground(self, degrees: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]: ...
        # (frames, 34) -> (planted (frames, 34), location (frames, 3)), or (dances, frames, 34) -> (dances,
        # frames, 34), (dances, frames, 3): the dance with its feet planted, the root bone's location

class FloorMeter:
    def __init__(self, fps: float, floor: float, above: float, below: float) -> None: ...
    def add(self, points: np.ndarray, root: Optional[np.ndarray] = None) -> None: ...  # (n, 3), (3,)
    def figures(self) -> dict: ...
        # frames, on_floor, median_height, deepest, highest, median_slide, slide_samples,
        # largest_root_step, largest_speed_change, largest_point_speed_change, snapping
