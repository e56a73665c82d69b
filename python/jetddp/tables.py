"""The program's CSV rows (grid.csv, path.csv) as numpy structured arrays, or pandas.

    DTYPE = dtype_of(_jetddp.grid_header, {"loss": "U16", "converged": "?"})   # others f8
    table([parse_row(text, DTYPE) for text in rows], DTYPE, output=None)
"""
import numpy as np


def dtype_of(header, types):
    """A structured dtype of a CSV header: `types` by column name, float64 otherwise."""
    return np.dtype([(c, types.get(c, "f8")) for c in header.split(",")])


def parse_row(text, dtype):
    """One CSV row (the program's formatting: %.17g numbers, 1/0 flags) as a tuple of dtype's
    fields."""
    out = []
    for name, field in zip(dtype.names, text.strip().split(",")):
        kind = dtype[name].kind
        if kind == "U":
            out.append(field)
        elif kind == "b":
            out.append(field == "1")
        else:
            out.append(int(field) if kind == "i" else float(field))
    return tuple(out)


def table(rows, dtype, output):
    """numpy structured array ("numpy"), pandas.DataFrame ("pandas"), or None: pandas when it
    is installed, else numpy."""
    if output not in (None, "numpy", "pandas"):
        raise ValueError("output must be None, 'numpy' or 'pandas', got %r" % (output,))
    array = np.array(rows, dtype=dtype)
    if output == "numpy":
        return array
    try:
        import pandas
    except ImportError:
        if output == "pandas":
            raise
        return array
    return pandas.DataFrame.from_records(array)
