"""A run's output folder (`spudsim run SCENE --out DIR`): results.h5, and summary.json for a metering run."""
import json
import os

from .errors import ResultsError, located
from .results import Results


def read_summary(path):
    """summary.json (written by write_summary_json, src/io/device_results.cpp) as a dict."""
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise ResultsError(located(path, "", "no such file")) from None
    except (OSError, ValueError) as e:
        raise ResultsError(located(path, "", f"not a readable summary ({e})")) from None


class Run:
    """An output folder: `results` (Results), `summary` (dict, None where the folder has no summary.json:
    a run without a device section)."""

    def __init__(self, folder):
        folder = str(folder)
        if os.path.isfile(folder):  # given results.h5 itself
            folder = os.path.dirname(folder) or "."
        if not os.path.isdir(folder):
            raise ResultsError(located(folder, "", "no such folder"))
        self.folder = folder
        self.results = Results(os.path.join(folder, "results.h5"))
        summary = os.path.join(folder, "summary.json")
        self.summary = read_summary(summary) if os.path.exists(summary) else None

    def close(self):
        self.results.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
