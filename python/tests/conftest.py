"""Shared helpers: the repository root, the CLI binary and how to run it.

The round trips compare the package with `target/release/slimepath` (built by `cargo test
--release`, which .ci/run runs first), or the binary named by $SLIMEPATH_CLI. Every test runs
in the repository root, so the package and the CLI see the same relative paths (which the
plan reports record).
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("SLIMEPATH_CLI", ROOT / "target" / "release" / "slimepath"))


@pytest.fixture(autouse=True)
def in_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def cli(*args, expect=None):
    """Runs the CLI in the repository root; returns (exit code, stdout, stderr)."""
    if not CLI.exists():
        pytest.fail(f"{CLI} is missing: build it with `cargo build --release` (or set SLIMEPATH_CLI)")
    p = subprocess.run([str(CLI), *map(str, args)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    if expect is not None:
        assert p.returncode == expect, (p.returncode, p.stdout, p.stderr)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The CLI's exit code and the message after `error: ` on its last stderr line."""
    code, _, err = cli(*args)
    line = [l for l in err.splitlines() if l.startswith("error: ")][-1]
    return code, line[len("error: "):]


def without_times(doc):
    """A report with every wall-clock field removed (the only fields that differ between runs)."""
    if isinstance(doc, dict):
        return {k: without_times(v) for k, v in doc.items() if "time" not in k}
    if isinstance(doc, list):
        return [without_times(v) for v in doc]
    return doc


def load_json(path):
    with open(path) as f:
        return json.load(f)
