import contextlib
import functools
import json
import math
import os
import signal
import threading
from pathlib import Path

# before numpy loads (matplotlib imports it): the kernels the Makefile pins, so a
# bare `pytest` computes the same bits as `make test` on any x86-64 processor
os.environ.setdefault("OPENBLAS_CORETYPE", "Haswell")
os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", "X86_V4 AVX512_ICL AVX512_SPR")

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


@contextlib.contextmanager
def time_limit(seconds: int):
    """Fail the test instead of hanging (a cluster that does not answer, a walk that
    never ends): a TimeoutError after ``seconds``."""

    def stop(signum, frame):
        raise TimeoutError(f"test took longer than {seconds} s")

    old = signal.signal(signal.SIGALRM, stop)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


#: The mimetype of a value that a notebook glues into its page's text.
GLUED = "application/papermill.record/text/plain"


def glued_as_compared(text: str) -> str:
    """A glued number as nbval compares it: 6 significant digits, and below 1e-9 in
    size (a rounding-level check, such as an energy error) only that it is below.

    Glued values are stored at full precision, and the last bits of a float differ
    between processors (numba compiles for the one it runs on; numpy and OpenBLAS pick
    kernels by it): 2.147477888583481 against 2.14747788858348. The pages show these
    values with 0-4 digits. A rounding-level value is noise in all its digits (9e-14
    on one processor, 1e-13 on another). Text that is not a float is compared as it
    is.
    """
    try:
        value = float(text)
    except (TypeError, ValueError):
        return text
    if text.strip().lstrip("-").isdigit() or value == 0.0 or value != value:
        return text
    return "below 1e-9" if abs(value) < 1e-9 else f"{value:.6g}"


def _compare_glued_as_shown():
    """Make nbval compare glued floats by glued_as_compared (nbval has no per-mimetype
    sanitizer; this runs wherever the tests are collected, as `make test` does)."""
    try:
        from nbformat import from_dict
        from nbval.plugin import IPyNbCell
    except ImportError:
        return
    compare = IPyNbCell.compare_outputs

    def compare_outputs(self, test, ref, skip_compare=None):
        def rounded(outputs):
            out = []
            for o in outputs:
                if GLUED in o.get("data", {}):
                    data = {**o["data"], GLUED: glued_as_compared(o["data"][GLUED])}
                    o = from_dict({**o, "data": data})  # nbval reads outputs' attributes
                out.append(o)
            return out

        return compare(self, rounded(test), rounded(ref), skip_compare)

    IPyNbCell.compare_outputs = compare_outputs


_compare_glued_as_shown()

#: Under `make mutation` a mutant is tested by its own module's test files (issue
#: 21): the registry's and the CLI's tests run the whole book (20-90 s a mutant)
#: and would check a library function only through the thesis's numbers.
OWN_TESTS = {
    "bouncing.lyapunov.": ("test_lyapunov.py", "test_two_trajectory.py"),
    "bouncing.orbits.": ("test_orbits.py", "test_branches.py", "test_curves.py", "test_grazes.py"),
    "bouncing.maps.": ("test_maps.py",),
    "bouncing.book.comparisons.": ("test_comparisons.py", "test_tables.py"),
    "bouncing.spectrum.": ("test_spectrum.py",),
    "bouncing.measures.": ("test_measures.py",),
    "bouncing.damping.": ("test_damping.py",),
}
#: The refusals of bad input, tested for every module in one file.
SHARED_TESTS = ("test_bad_input.py",)


def pytest_collection_modifyitems(config, items):
    """Under `make mutation`, run only the mutated module's own tests (OWN_TESTS),
    the quickest first (`quickest_first`)."""
    mutant = os.environ.get("MUTANT_UNDER_TEST", "")
    own = next((f for prefix, f in OWN_TESTS.items() if mutant.startswith(prefix)), None)
    if "__mutmut_" not in mutant or own is None:
        return
    keep = [item for item in items if item.path.name in own + SHARED_TESTS]
    drop = [item for item in items if item.path.name not in own + SHARED_TESTS]
    if drop:
        config.hook.pytest_deselected(items=drop)
    items[:] = quickest_first(keep, _mutmut_durations(config.rootpath))


@functools.cache
def _mutmut_durations(root) -> dict[str, float]:
    """Each test's time in mutmut's record of the unmutated run (empty if none)."""
    path = Path(root) / "mutmut-stats.json"
    try:
        return json.loads(path.read_text(encoding="utf-8")).get("duration_by_test", {})
    except (OSError, ValueError):
        return {}


def quickest_first(items, seconds: dict[str, float]):
    """The items file by file, the quickest file first and the quickest test first
    within each (a mutant stops at its first failing test, and mutmut hands the tests
    over in a set's order: 34 s of one map test could come before a 0.1 s one that
    fails). A file's tests stay together, so its module fixtures are made once."""
    files: dict = {}
    for index, item in enumerate(items):
        files.setdefault(item.path, []).append((seconds.get(item.nodeid, 0.0), index, item))
    groups = sorted(files.values(), key=lambda group: (sum(s for s, _, _ in group), group[0][1]))
    return [item for group in groups for _, _, item in sorted(group, key=lambda t: t[:2])]


#: Under `make mutation`, the longest a test's call may take: this many seconds plus
#: MUTANT_TEST_FACTOR times its time in mutmut's record of the unmutated run. Run
#: unmutated as a mutant's tests are, with mutmut busy on both cores, the closest calls
#: were 14.7 s of 26 (a two-worker cluster, whose own time_limit of 180 s replaces this
#: one) and 6.5 s of 15 (the first test to load the book's pages, recorded as 0 s).
MUTANT_TEST_FLOOR = 15
MUTANT_TEST_FACTOR = 20


def mutant_test_limit(recorded: float) -> int:
    """The whole seconds a mutant's test may run, given its unmutated time ``recorded``:
    a floor for the tests that take milliseconds (a forked pytest on a busy machine)
    plus a multiple far above any machine's spread."""
    return MUTANT_TEST_FLOOR + math.ceil(MUTANT_TEST_FACTOR * recorded)


def _mutant_limit(item, phase: str) -> int | None:
    """The seconds ``item``'s ``phase`` may take under a mutant (None: not timed)."""
    mutant = os.environ.get("MUTANT_UNDER_TEST", "")
    if "__mutmut_" not in mutant or threading.current_thread() is not threading.main_thread():
        return None
    if phase == "setup":  # a fixture's set-up has no recorded time: the floor alone
        return mutant_test_limit(0.0)
    return mutant_test_limit(_mutmut_durations(item.config.rootpath).get(item.nodeid, 0.0))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_setup(item):
    """Under `make mutation`, a test's fixtures that outlast the floor of
    `mutant_test_limit` fail it with a TimeoutError (a module fixture that runs a
    mutated bisection for ever; the slowest set-up here takes 0.4 s unmutated)."""
    limit = _mutant_limit(item, "setup")
    with contextlib.nullcontext() if limit is None else time_limit(limit):
        yield


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_call(item):
    """Under `make mutation`, a test whose call outlasts `mutant_test_limit` fails with
    a TimeoutError, so a mutant that makes its test loop for ever (a time that never
    advances) is failed by that test, not stopped by mutmut's limit on all its tests'
    time ((their time + 10 s) x 3 of wall time), which records no verdict and took
    1-6 min of a core here."""
    limit = _mutant_limit(item, "call")
    with contextlib.nullcontext() if limit is None else time_limit(limit):
        yield


@pytest.fixture
def newton_steps(monkeypatch):
    """A spy on a module's periodic_orbit: ``spy(module)`` returns the list that gets
    the ``max_steps`` of every call made through it, in order."""

    def spy(module):
        steps, newton = [], module.periodic_orbit

        def counted(*args, max_steps):
            steps.append(max_steps)
            return newton(*args, max_steps=max_steps)

        monkeypatch.setattr(module, "periodic_orbit", counted)
        return steps

    return spy


#: Where the unmutated code's registry is kept for the comparisons' mutants, in the
#: shared cache (under the mutated tree's fingerprint, which every mutant shares).
UNMUTATED_REGISTRY = "registry-unmutated.pkl"


@pytest.fixture(autouse=True, scope="session")
def _results_cache_per_mutant(tmp_path_factory):
    """Under `make mutation`, each mutant's run keeps its results to itself: the stored
    results are keyed by the code's fingerprint, which every mutant of a file shares.

    The one exception is the registry of comparisons, which takes 95 s to compute and
    which most tests of the comparisons read: mutmut's run of the unmutated tests (its
    "clean" run, MUTANT_UNDER_TEST empty) leaves its registry in the shared cache, and
    each mutant of ``bouncing.book.comparisons`` starts from a copy of it. A test that
    reads it runs the mutated code on the unmutated records, so a mutant that changes
    how records are made is left to the tests that make them (fewer kills, never a
    false one); without the copy every such mutant timed out."""
    mutant = os.environ.get("MUTANT_UNDER_TEST")
    if mutant is None:
        yield
        return
    import shutil

    from bouncing.diskcache import cache_dir, code_fingerprint

    unmutated = cache_dir() / UNMUTATED_REGISTRY  # the shared cache, before the patch
    patch = pytest.MonkeyPatch()
    root = tmp_path_factory.mktemp("mutant-results")
    patch.setenv("BOUNCING_CACHE", str(root))
    patch.setenv("BOUNCING_MAP_CACHE", str(root / "maps"))
    own = root / code_fingerprint() / "registry.pkl"
    if mutant.startswith("bouncing.book.comparisons.") and unmutated.exists():
        own.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(unmutated, own)
    yield
    patch.undo()
    if mutant == "" and own.exists():
        unmutated.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(own, unmutated)


@pytest.fixture(autouse=True, scope="session")
def _map_workers_in_process_for_mutation_stats():
    """While mutmut records which tests reach which function (MUTANT_UNDER_TEST is
    "stats"), a map's local cluster runs its workers as threads of this process:
    calls made in worker processes go unrecorded, and their mutants would get no
    tests. The mutants themselves run on the clusters the tests ask for."""
    if os.environ.get("MUTANT_UNDER_TEST") != "stats":
        yield
        return
    import distributed

    real = distributed.LocalCluster

    def in_process(*args, **kwargs):
        kwargs.pop("host", None)
        return real(*args, **(kwargs | {"processes": False}))

    patch = pytest.MonkeyPatch()
    patch.setattr(distributed, "LocalCluster", in_process)
    yield
    patch.undo()


#: The fixture scopes whose one value several tests of a module check.
_SHARED_SCOPES = ("module", "class")


def pytest_sessionfinish(session):
    """While mutmut records which tests reach which function (MUTANT_UNDER_TEST is
    "stats"), a test that shares a module- or class-scoped fixture with a test that
    reached a function is recorded as reaching it too. The fixture runs in the setup
    of the first test that asks for it, so mutmut credits that test alone with every
    call the fixture made, and the later tests that check the fixture's results would
    never run against those functions' mutants."""
    if os.environ.get("MUTANT_UNDER_TEST") != "stats":
        return
    from collections import defaultdict

    from mutmut.state import state

    def node(item):
        return item.nodeid.removeprefix("mutants/")

    sharing = defaultdict(set)  # (module, fixture) -> the tests that use it
    for item in session.items:
        for name, defs in item._fixtureinfo.name2fixturedefs.items():
            if defs and defs[-1].scope in _SHARED_SCOPES:
                sharing[(item.path, name)].add(node(item))
    partners = defaultdict(set)
    for tests in sharing.values():
        for t in tests:
            partners[t] |= tests
    for tests in state().tests_by_mangled_function_name.values():
        tests |= {p for t in list(tests) for p in partners.get(t, ())}
