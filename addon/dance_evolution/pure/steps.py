"""Long work as steps: a generator yields (fraction done, what comes next) before each step and returns its
result. operators/jobs.py runs one step per timer tick in a window; run() runs them all at once (scripts,
farm jobs, background Blender). A step left half done is undone by the generator's own `finally`."""


def run(steps, progress=None):
    """Every step of `steps` (a generator); returns what it returns. progress(fraction, text), if given,
    is called before each step."""
    while True:
        try:
            fraction, text = next(steps)
        except StopIteration as done:
            return done.value
        if progress is not None:
            progress(fraction, text)
