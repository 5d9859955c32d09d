"""The one exception of the package, worded like the C++ ResultsReader's (src/io/results_reader.h).

Every message begins with the file it is about, then, for a read inside a group, the group:
"out/run/results.h5: /frames/000003: no dataset velocity". A user with several runs open then knows
which file is at fault without a traceback.
"""


class ResultsError(Exception):
    """A results folder, results.h5 or summary.json that cannot be read as spudsim wrote it."""


def located(path, where, message):
    """The C++ reader's "<path>: <where>: <message>" (where may be empty)."""
    return f"{path}: {where + ': ' if where else ''}{message}"
