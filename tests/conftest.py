import matplotlib

matplotlib.use("Agg")  # tests never open a window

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
