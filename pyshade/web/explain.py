"""What the web page draws each object with: the ES variant of its shading model (the
files it is built from, its size) or what GLSL ES 3.00 cannot draw of it, by name."""

from __future__ import annotations

from dataclasses import dataclass

from ..plan import features_for
from ..scene import Scene
from ..variant.gles import gles_program_files, gles_refusals, gles_sources
from ..variant.source import ShaderFeatures
from ..variant.switch_table import report_features


@dataclass(frozen=True)
class GlesReport:
    """One object's gles300 variant, or the reasons it has none."""

    object_name: str
    features: ShaderFeatures
    programs: dict[str, str]    # stage -> file under shaders/programs/
    source_bytes: dict[str, int]
    refused: tuple[str, ...]    # what ES 3.00 cannot draw of it (then no sources)

    def lines(self) -> list[str]:
        if self.refused:
            return [f"{self.object_name}: not drawn by the gles300 target: "
                    + "; ".join(self.refused)]
        files = ", ".join(f"{stage.split('_')[0]} {name} {self.source_bytes[stage] / 1024:.1f}"
                          " KiB" for stage, name in self.programs.items())
        return [f"{self.object_name}: gles300 ({files})",
                f"  features: {report_features(self.features)}"]


def explain_gles(scene: Scene) -> list[GlesReport]:
    """One report per object of ``scene``'s main pass, in scene order."""
    scene = scene.prepared()
    reports = []
    for obj in scene.objects:
        features = features_for(scene, obj, "main")
        refused = tuple(gles_refusals(features))
        sources = {} if refused else gles_sources(features)
        reports.append(GlesReport(
            obj.name, features, {} if refused else gles_program_files(features),
            {stage: len(source.text) for stage, source in sources.items()}, refused))
    return reports
