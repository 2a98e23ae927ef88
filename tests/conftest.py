import os

import matplotlib

matplotlib.use("Agg")  # tests never open a window

import pytest
from hypothesis import HealthCheck, settings

# Property tests are deterministic and bounded: a fixed seed (derandomize), no
# example database between runs, and few examples, so the suite stays fast and
# a failure reproduces on every machine.
settings.register_profile(
    "bouncing",
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=20,
    suppress_health_check=[HealthCheck.too_slow],
    print_blob=True,
)
settings.load_profile("bouncing")


@pytest.fixture(autouse=True, scope="session")
def _results_cache_per_mutant(tmp_path_factory):
    """Under `make mutation`, each mutant's run keeps its results to itself: the stored
    results are keyed by the code's fingerprint, which every mutant of a file shares."""
    if "MUTANT_UNDER_TEST" not in os.environ:
        yield
        return
    patch = pytest.MonkeyPatch()
    root = tmp_path_factory.mktemp("mutant-results")
    patch.setenv("BOUNCING_CACHE", str(root))
    patch.setenv("BOUNCING_MAP_CACHE", str(root / "maps"))
    yield
    patch.undo()
