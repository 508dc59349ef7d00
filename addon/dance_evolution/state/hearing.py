"""How the scene's population hears: the hearing options of a new population, shown back in the
scene's settings, and the population's song heard with its hearing (cached by songs.py)."""

from .. import core
from . import songs, storage
from .live import require
from .songs import SongProblem


def hearing_from_settings(settings):
    """The HearingParams a new population gets from the scene's hearing options."""
    _core = core.require()
    hearing = _core.hearing_preset(settings.hearing_preset.lower())
    if settings.use_custom_hearing:
        # hearing.preset keeps the preset's name: the core accepts only its own presets' names there.
        hearing.bands = _core.BandLayout.paper if settings.bands == 'PAPER' else _core.BandLayout.log
        hearing.alpha, hearing.beta, hearing.gamma = settings.alpha, settings.beta, settings.gamma
    hearing.validate()
    return hearing


def show_hearing(settings, hearing):
    """Show a population's hearing in the scene's options (after starting from saved dancers)."""
    name = str(hearing.preset).upper()
    if name in ('MUSICAL', 'PAPER'):
        settings.hearing_preset = name
        preset = core.require().hearing_preset(name.lower())
        same = songs.hearing_key(preset) == songs.hearing_key(hearing)
    else:
        same = False
    if not same:
        settings.use_custom_hearing = True
        settings.bands = 'PAPER' if str(hearing.bands).endswith("paper") else 'LOG'
        settings.alpha, settings.beta, settings.gamma = hearing.alpha, hearing.beta, hearing.gamma
    else:
        settings.use_custom_hearing = False


def heard_song(scene, population=None, progress=None):
    """The song the population dances to, heard with its hearing (cached)."""
    if population is None:
        population = require(scene)
    path = songs.song_settings(population).get("path") or storage.settings(scene).song_path
    song = songs.listen(path, population.hearing, progress)
    try:
        population.check_song(song.kind, songs.absolute(path))  # the core's one check of the kind
    except ValueError as error:
        raise SongProblem(str(error)) from error
    return song
