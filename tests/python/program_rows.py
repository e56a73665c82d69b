"""The comparison of a jetddp table with the rows of the program's CSV (grid.csv, path.csv)."""


def assert_rows_equal(table, rows):
    """Same columns, same rows: every field but solve_time_s equal, floats to the last bit."""
    assert list(table.dtype.names) == list(rows[0].keys()) and len(table) == len(rows)
    for got, want in zip(table, rows):
        for name in table.dtype.names:
            if name == "solve_time_s":
                continue
            kind, text = table.dtype[name].kind, want[name]
            expected = text == "1" if kind == "b" else text if kind == "U" else float(text)
            assert got[name] == expected, (name, got, want)
