"""The shipped binaries (build/fmus: glibc 2.17 baseline, built by cargo-zigbuild) compute the
same numbers as a native build against this machine's glibc (build/fmus-native, made by
`scripts/build_fmus.sh --native`): the reference run of each FMU's documentation page
(scripts/doc_plots.py) is compared bit for bit, every recorded variable at every step."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from support import REPO

sys.path.insert(0, str(REPO / "scripts"))  # doc_plots.py, the build step of build_fmus.sh
import doc_plots  # noqa: E402
from seatvib.interface import FMU_IDS  # noqa: E402

SHIPPED = REPO / "build" / "fmus"
NATIVE = REPO / "build" / "fmus-native"


@pytest.mark.parametrize("model_id", FMU_IDS)
def test_portable_build_is_bit_identical_to_native(model_id):
    shipped, native = SHIPPED / f"{model_id}.fmu", NATIVE / f"{model_id}.fmu"
    for path, how in ((shipped, "bash scripts/build_fmus.sh"), (native, "bash scripts/build_fmus.sh --native")):
        assert path.is_file(), f"{path} missing: run {how}"
    a = doc_plots.reference_run(shipped)
    b = doc_plots.reference_run(native)
    assert a.keys() == b.keys()
    assert len(a) >= 5
    steps = 0
    for name in a:
        x, y = np.ascontiguousarray(a[name]), np.ascontiguousarray(b[name])
        assert x.shape == y.shape, name
        steps = max(steps, x.size)
        if x.tobytes() != y.tobytes():
            diff = np.flatnonzero(x.view(np.uint64) != y.view(np.uint64))
            i = int(diff[0])
            pytest.fail(f"{model_id}: {name} differs at sample {i} of {x.size}: shipped "
                        f"{x.flat[i]!r}, native {y.flat[i]!r} ({diff.size} samples differ)")
    assert steps >= 1000
