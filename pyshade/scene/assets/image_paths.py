"""Where the image a mesh file names lies: as written, relative to the file's folder; or,
where nothing is there, the name's last component beside the file.

Exporters write the path an image had on the author's machine (``images/duckCM.png``,
``C:\\textures\\wood.jpg``) and the image is shipped beside the model: pybullet_data's
duck.dae names ``images/duckCM.png`` with ``duckCM.png`` beside it. trimesh looks the
base name up the same way, so every viewer built on it shows the texture; drawing the
model untextured would be a refusal in all but name. The lookup is noted.
"""

from __future__ import annotations

from pathlib import Path


def find_image(name: str, base_dir: Path) -> tuple[Path | None, str]:
    """The image file ``name`` means (backslashes read as folder separators) and a note
    where it was found by its base name instead; (None, "") where neither exists."""
    written = name.replace("\\", "/")
    target = base_dir / written
    if target.is_file():
        return target, ""
    beside = base_dir / Path(written).name
    if Path(written).name and beside.is_file():
        return beside, (f"image {name!r} not found where named: {beside.name!r} beside the "
                        "file drawn instead")
    return None, ""
