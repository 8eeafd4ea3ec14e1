"""Output files: render outputs in the conventions datasets and vision tools use
(:mod:`.dataset_files`), written atomically (:mod:`.atomic`), colour encoded linear or
sRGB (:mod:`.encoding`), and frames shown in Jupyter (:mod:`.notebook`)."""

from .dataset_files import depth_millimetres, png16_bytes, save_outputs

__all__ = ["depth_millimetres", "png16_bytes", "save_outputs"]
