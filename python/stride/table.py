"""A table with named columns over one numpy array (rows x columns)."""
import numpy as np


class Table:
    """Named columns over a 2-D float64 array.

    ``t["knee_flexion_r"]`` is a column (a view, no copy), ``t[["a", "b"]]`` a
    table of those columns, ``t.data`` the whole array, ``t.names`` the column
    names, ``len(t)`` the number of rows. ``t.to_pandas()`` makes a DataFrame
    when pandas is installed (it is not required).
    """

    def __init__(self, names, data, name="", comments=()):
        self.names = list(names)
        self.data = np.asarray(data, dtype=float).reshape(-1, len(self.names)) if self.names else np.empty((0, 0))
        self.name = name
        self.comments = list(comments)
        self._index = {n: i for i, n in enumerate(self.names)}

    def __getitem__(self, key):
        if isinstance(key, str):
            if key not in self._index:
                raise KeyError(f"no column '{key}' in the table {self.name or ''} (see .names)")
            return self.data[:, self._index[key]]
        if isinstance(key, (list, tuple)):
            return Table(key, np.column_stack([self[k] for k in key]) if key else [], self.name)
        raise TypeError("index a Table by a column name or a list of names")

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        return self.data.shape[0]

    def __iter__(self):
        return iter(self.names)

    def keys(self):
        return list(self.names)

    @property
    def shape(self):
        return self.data.shape

    def to_dict(self):
        """{name: column} (views into the table's array)."""
        return {n: self.data[:, i] for i, n in enumerate(self.names)}

    def to_pandas(self):
        import pandas as pd  # optional
        return pd.DataFrame(self.data, columns=self.names)

    def __repr__(self):
        cols = ", ".join(self.names[:6]) + (", ..." if len(self.names) > 6 else "")
        return f"<stride.Table {self.name} {len(self)} rows x {len(self.names)} columns: {cols}>"
