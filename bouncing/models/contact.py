"""Gravity and the contact laws: how the ground acts on the contact spring's end."""

from __future__ import annotations

import numpy as np

__all__ = ["G", "CONTACT_LAWS"]

#: Standard gravity used throughout; the thesis's printed numbers imply 9.81 m/s^2.
G = 9.81

#: How the ground acts on the contact spring's end while it touches (x <= 0):
#: "linear": spring and damper force whatever its sign (the damper may pull the
#: foot down just before lift-off); "no-tension": the force is clipped at zero,
#: so the ground only pushes and the foot leaves when the force vanishes. The
#: two agree when there is no damping. The thesis does not say which it used.
CONTACT_LAWS = ("linear", "no-tension")


def _in_contact(q, qd, k, c, law):
    """Ground mode: contact coordinate q <= 0, and (no-tension) a ground force >= 0."""
    q = np.asarray(q)
    touching = q <= 0.0
    if law == "no-tension" and c > 0.0:
        touching &= -(k * q + c * np.asarray(qd)) >= 0.0
    return touching
