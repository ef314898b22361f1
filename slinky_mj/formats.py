"""Numbers as the reports print them, and results as plain JSON: one formatting rule for every workflow."""

import math

import numpy as np


def num(value, spec: str = ".4g", missing: str = "-") -> str:
    """`value` formatted with `spec`; `missing` for None, NaN or an infinity; strings as they are."""
    if value is None:
        return missing
    if isinstance(value, str):
        return value
    if isinstance(value, (float, np.floating)) and not math.isfinite(value):
        return missing
    return format(value, spec)


def pct(value, spec: str = "+.1f", missing: str = "-") -> str:
    """A fraction as a percentage (0.123 -> "+12.3 %"); `missing` for None."""
    return missing if value is None else f"{100 * value:{spec}} %"


def json_ready(value):
    """Plain JSON types, recursively; NaN and infinities become None."""
    if isinstance(value, dict):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, (np.floating, float)):
        value = float(value)
        return value if math.isfinite(value) else None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.ndarray):
        return json_ready(value.tolist())
    return value
