"""The RoSe toolkit from Python.

Catalogs (read-only), their samples, renditions and benchmarks, each pair's pixels as numpy arrays
read by the toolkit's own readers, rose-bench's metrics, its predictors, its benchmark runs (of any
Python callable too) and its reports, all through the C++ libraries (the extension
``rose_stereo._native``); rose_stereo.dataset.StereoDataset feeds the pairs to PyTorch.
docs/python.md shows them in use::

    import rose_stereo
    catalog = rose_stereo.Catalog("out/catalog.db")
    for rendition in catalog.renditions(weather="fog"):
        frame = rendition.load()            # frame.left: H x W x 3 uint8 RGB
        score = rose_stereo.score(my_model(frame.left, frame.right), frame)
        print(rendition.split_label, score.metrics()["epe"])
"""

from ._native import (
    Benchmark,
    BenchmarkItem,
    Catalog,
    CatalogBusyError,
    CatalogCorruptError,
    CatalogError,
    Dataset,
    FileError,
    Frame,
    MismatchError,
    Predictor,
    Rendition,
    Sample,
    Score,
    TrainingRun,
    UsageError,
    __version__,
    run_benchmark,
    score,
    write_report,
)

__all__ = [
    "Benchmark",
    "BenchmarkItem",
    "Catalog",
    "CatalogBusyError",
    "CatalogCorruptError",
    "CatalogError",
    "Dataset",
    "FileError",
    "Frame",
    "MismatchError",
    "Predictor",
    "Rendition",
    "Sample",
    "Score",
    "TrainingRun",
    "UsageError",
    "__version__",
    "run_benchmark",
    "score",
    "write_report",
]
