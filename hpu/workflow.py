"""Glue for ``workflow/scripts``: the script's config and its log file.

Scripts stay thin: they call :func:`script_config`, then hpu functions, then the
writers of :mod:`hpu.io`.
"""

from __future__ import annotations

import contextlib
import logging
import sys


def script_config(snakemake) -> dict:
    """The config subset the rule passed as ``params.config`` (see ``stage_config`` in common.smk).

    Also sends Python warnings and logging of the script to the rule's log file.
    """
    if snakemake.log:
        handler = logging.FileHandler(snakemake.log[0], mode="w")
        logging.basicConfig(level=logging.INFO, handlers=[handler], force=True)
        logging.captureWarnings(True)
    return snakemake.params.config


@contextlib.contextmanager
def stdout_to_log(snakemake):
    """Redirect stdout and stderr to the rule's log within the block."""
    if not snakemake.log:
        yield
        return
    with open(snakemake.log[0], "a") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        yield
    sys.stdout.flush()
