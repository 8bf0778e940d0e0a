"""The Python benchmark runs (its figures are in the README; speed is never asserted here)."""
import pathlib
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_bench_python_runs_and_reports_every_row():
    result = subprocess.run([sys.executable, str(REPO / "tools" / "python" / "bench_python.py"),
                             "--quick"], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    rows = [line for line in result.stdout.splitlines() if line.startswith("| ")]
    assert len(rows) == 5  # the header and four figures
    assert "scans/s" in rows[1] and "real time" in rows[4]
