"""JSON that remembers where each value was: the line of every object, of every key's value and of every
array item, so that a problem found after parsing (a missing file, a wrong type) can name its line.

Python's own decoder does the parsing (its syntax errors already carry a line and a column); we only
wrap its object and array steps. The pure-Python scanner (json.scanner.py_make_scanner) calls them
through the decoder's `parse_object` and `parse_array` attributes and hands each one the scanner it
uses for the values inside: wrapping that scanner tells us where each value starts.

    value = loads(text)            # raises JSONDecodeError (lineno, colno), or DuplicateKey
    value.line                     # an Object's or Array's first line
    value.lines["key"]             # the line of an Object's value for "key"
    array.lines[i]                 # the line of an Array's item i
"""

import bisect
import json
import json.decoder
import json.scanner


class Object(dict):
    """A JSON object: a dict with `line` (of its "{") and `lines` {key: line of the key's value}."""
    line = 1
    lines = {}


class Array(list):
    """A JSON array: a list with `line` (of its "[") and `lines` [line of each item]."""
    line = 1
    lines = []


class DuplicateKey(ValueError):
    def __init__(self, key, line):
        super().__init__(f"the key {key!r} appears twice in one object")
        self.key, self.lineno = key, line


class _Constant(Exception):
    pass


def _refuse_constant(name):
    raise _Constant(f"{name} is not a JSON number")


def loads(text):
    """Parse `text` into Objects, Arrays and plain values. NaN and Infinity are refused."""
    newlines = [index for index, char in enumerate(text) if char == "\n"]

    def line_of(position):
        return bisect.bisect_left(newlines, position) + 1

    def recording(scan_once, starts):
        def scan(string, index):
            starts.append(index)
            try:
                return scan_once(string, index)
            except _Constant as refused:  # the innermost value that holds it says where
                raise json.JSONDecodeError(str(refused), string, index) from None
        return scan

    def parse_object(s_and_end, strict, scan_once, _object_hook, _pairs_hook, memo=None):
        starts = []
        pairs, end = json.decoder.JSONObject(s_and_end, strict, recording(scan_once, starts), None, list, memo)
        result = Object()
        result.line, result.lines = line_of(s_and_end[1] - 1), {}
        for (key, value), start in zip(pairs, starts):
            if key in result:
                raise DuplicateKey(key, line_of(start))
            result[key], result.lines[key] = value, line_of(start)
        return result, end

    def parse_array(s_and_end, scan_once):
        starts = []
        items, end = json.decoder.JSONArray(s_and_end, recording(scan_once, starts))
        result = Array(items)
        result.line, result.lines = line_of(s_and_end[1] - 1), [line_of(start) for start in starts]
        return result, end

    decoder = json.JSONDecoder(parse_constant=_refuse_constant)
    decoder.parse_object, decoder.parse_array = parse_object, parse_array
    decoder.scan_once = recording(json.scanner.py_make_scanner(decoder), [])
    return decoder.decode(text)
