"""Times ten ISO 2631-1 weighted r.m.s. values of a 30 s record at 1 kHz (issue 24): before the
response cache (W(j 2 pi f) evaluated at all 32,769 bins on every call, as iso2631.weight did),
after it (one cached response per (weighting, nfft, fs)), one call per record and one 2-D call
over the ten records. Prints the median and min of the repeats in ms; a benchmark, not a test.

    python scripts/bench/weighting_cache.py [--repeats 15]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python" / "src"))
from seatvib import iso2631  # noqa: E402


def uncached_weighted_rms(a, fs, name, skip_s=0.0):
    """iso2631.weighted_rms without the cache (the fft method; the response evaluated at every
    bin on every call, as before; the product in the same reproducible real arithmetic)."""
    n = a.shape[-1]
    nfft = 1 << int(math.ceil(math.log2(max(2 * n, 2))))
    X = np.fft.rfft(a, n=nfft)
    f = np.fft.rfftfreq(nfft, d=1.0 / fs)
    W = iso2631.weighting_response(name, f)
    P = np.empty_like(X)
    P.real = X.real * W.real - X.imag * W.imag
    P.imag = X.real * W.imag + X.imag * W.real
    aw = np.fft.irfft(P, n=nfft)[:n]
    aw = aw[int(round(skip_s * fs)):]
    return float(np.sqrt(np.mean(aw * aw)))


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(1e3 * (time.perf_counter() - t0))
    return statistics.median(times), min(times), result


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args()
    fs, seconds, skip = 1000.0, 30.0, 2.0
    records = np.random.default_rng(24).standard_normal((10, int(seconds * fs) + 1))
    names = ["Wk", "Wd"] * 5  # ten values over two weightings, as a sweep sample's five channels x two runs

    def before():
        return [uncached_weighted_rms(r, fs, w, skip) for r, w in zip(records, names)]

    def after_1d():
        return [iso2631.weighted_rms(r, fs, w, skip_s=skip) for r, w in zip(records, names)]

    def after_2d():
        out = [0.0] * len(names)
        for w in dict.fromkeys(names):
            rows = [i for i, n in enumerate(names) if n == w]
            for i, v in zip(rows, iso2631.weighted_rms(records[rows], fs, w, skip_s=skip)):
                out[i] = float(v)
        return out

    after_1d()  # fill the cache (a sweep computes each response once per worker process)
    rows = [("before (response per call)", *timed(before, args.repeats)),
            ("after, cached, one call per record", *timed(after_1d, args.repeats)),
            ("after, cached, 2-D call per weighting", *timed(after_2d, args.repeats))]
    reference = rows[0][3]
    print(f"ten weighted r.m.s. values, {seconds:g} s at {fs:g} Hz, {args.repeats} repeats")
    for label, median, best, values in rows:
        same = "identical" if values == reference else "DIFFERENT"
        print(f"{label:40s} median {median:7.2f} ms  min {best:7.2f} ms  ({same} values)")
    return 0 if all(r[3] == reference for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
