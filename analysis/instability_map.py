"""The instability map (SPEC section 11): per MD case, a transverse measure that compares across cases and strip widths."""
from __future__ import annotations

from . import diagnostics, instability, products
