"""How the pages print a number: to a few significant digits, so that 0.1216 and 0.1199 mm stay
apart where two decimals print both as 0.12 (one helper for every table a reader compares)."""


def significant(value, digits=3, missing="–"):
    """``value`` to ``digits`` significant digits ('%g': no trailing zeros); ``missing`` for None,
    NaN or anything that is not a number. A string that is not a number is returned as it is."""
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return value
    try:
        v = float(value)
    except (TypeError, ValueError):
        return missing
    return missing if v != v else "%.*g" % (digits, v)
