"""Building the LaTeX report (latexmk), reproducibly and atomically."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

from hpu.io import atomic_path


def build_pdf(main_tex: str, output_pdf: str, log_path: str, epoch: str = "0") -> None:
    """Run latexmk on ``main_tex`` from the repository root and move the PDF to ``output_pdf``.

    SOURCE_DATE_EPOCH and FORCE_SOURCE_DATE fix the dates pdfTeX writes, so two builds
    from the same inputs give the same PDF. The auxiliary files go to a build directory
    beside the output. Raises ``RuntimeError`` naming the log on failure.
    """
    main = Path(main_tex)
    out = Path(output_pdf)
    build = out.parent / "build"
    build.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, SOURCE_DATE_EPOCH=os.environ.get("SOURCE_DATE_EPOCH", epoch), FORCE_SOURCE_DATE="1")
    cmd = ["latexmk", "-g", "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
           f"-outdir={build}", str(main)]  # fmt: skip
    Path(log_path).parent.mkdir(parents=True, exist_ok=True)
    with open(log_path, "w") as log:
        proc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, check=False)
    if proc.returncode != 0:
        raise RuntimeError(
            f"latexmk failed on {main} (exit {proc.returncode}); see {log_path} and {build}/{main.stem}.log"
        )
    with atomic_path(out) as tmp:
        shutil.copyfile(build / f"{main.stem}.pdf", tmp)
