"""Feature rows on disk: ``vision.evaluate`` writes the backbone's features of every sampled pixel
to a file and the linear heads read them back a minibatch at a time, so that memory grows with
neither the minutes of data nor the number of labellers."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np


class FeatureStore:
    """Rows of float32 features appended to a file and read back by ``FeatureRows``, so that what
    ``gather`` collects stays on disk: memory grows with neither the minutes of data nor the
    number of labellers."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._file = open(path, "wb")  # closed by array()
        self.rows, self.width = 0, 0

    def append(self, rows: np.ndarray) -> None:
        rows = np.ascontiguousarray(rows, dtype=np.float32)
        if self.rows and rows.shape[1] != self.width:
            raise ValueError(f"{self.path}: rows of width {rows.shape[1]}, the store holds {self.width}")
        self.width = rows.shape[1]
        self._file.write(rows.tobytes())
        self.rows += len(rows)

    def array(self) -> FeatureRows:
        """The rows so far, (K, C), read from the file on demand."""
        self._file.close()
        return FeatureRows(self.path, self.rows, self.width)


class FeatureRows:
    """(K, C) float32 rows of a file, read with positional reads: only the rows asked for enter the
    process's memory. (A memory map kept every page that a random minibatch touched resident, and
    one row's read mapped about 0.5 MB of the file, so the evaluation's resident size grew with the
    minutes of data: 0.95 GB at 5 minutes, 1.64 GB at 15, of which 0.53 and 1.20 GB mapped file
    pages; with these reads 0.73 and 0.74 GB, benchmarks/results/vision/memory.json.) Takes a slice of
    rows or an array of row indices, as ``train_head`` and ``column_stats`` read them."""

    dtype = np.dtype(np.float32)

    def __init__(self, path: Path, rows: int, width: int) -> None:
        self._fd = -1
        self.path, self.shape = path, (rows, width)
        self._row_bytes = width * self.dtype.itemsize
        self._fd = os.open(path, os.O_RDONLY)
        size = os.fstat(self._fd).st_size
        if size != rows * self._row_bytes:
            self.close()
            raise ValueError(f"{path}: {size} bytes, not {rows} rows of {width} float32")

    def __len__(self) -> int:
        return self.shape[0]

    def _read(self, out: np.ndarray, first_row: int) -> None:
        """Consecutive rows into ``out`` (a read returns at most about 2 GB: go on until done)."""
        buf, offset = out.data.cast("B"), first_row * self._row_bytes
        while len(buf):
            done = os.preadv(self._fd, [buf], offset)
            if done <= 0:
                raise OSError(f"{self.path}: the file ends before row {offset // self._row_bytes}")
            buf, offset = buf[done:], offset + done

    def __getitem__(self, key: slice | np.ndarray | int) -> np.ndarray:
        n = len(self)
        if isinstance(key, slice):
            start, stop, step = key.indices(n)
            if step != 1:
                raise IndexError("FeatureRows takes slices with step 1")
            out = np.empty((max(stop - start, 0), self.shape[1]), self.dtype)
            if len(out):
                self._read(out, start)
            return out
        index = np.asarray(key)
        if index.dtype.kind not in "iu":
            raise IndexError(f"FeatureRows takes a slice or integer row indices, got {index.dtype}")
        flat = np.where(index < 0, index + n, index).ravel()
        if flat.size and (flat.min() < 0 or flat.max() >= n):
            raise IndexError(f"row index out of range for {n} rows")
        out = np.empty((flat.size, self.shape[1]), self.dtype)
        if out.size == 0:
            return out.reshape(*index.shape, self.shape[1])
        buf, size, fd = out.data.cast("B"), self._row_bytes, self._fd
        for j, row in enumerate(flat.tolist()):  # one read a row: a minibatch's rows are anywhere in the file
            if os.preadv(fd, [buf[j * size : (j + 1) * size]], row * size) != size:
                raise OSError(f"{self.path}: short read at row {row}")
        return out.reshape(*index.shape, self.shape[1])

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        rows = self[:]
        return rows if dtype is None else rows.astype(dtype)

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1

    def __del__(self) -> None:
        self.close()
