"""A work-around for Snakemake's scheduler loop, installed by the workflow (``workflow/rules/common.smk``).

Snakemake's job scheduler (9.x) ends every pass of its loop by starting a ``threading.Timer`` that wakes the
loop again after the rate limit's timespan (``--max-jobs-per-timespan``, default 100/1s). Each wake-up is a
pass, and each pass starts a further timer, so every finished job adds a timer chain that never ends: late in
the default run (about 200 jobs) its process held some 130 threads and spent a quarter of one of the two cores
re-selecting jobs (checking every input of every ready job, code files included), up to a hundred times a
second. One pending timer serves the rate limit just as well: when it fires, the pass it wakes starts the next
one if the limit still holds jobs back (snakemake/snakemake#3804 reports the thread growth).
"""

from __future__ import annotations

import threading


def one_reevaluation_timer() -> bool:
    """Make Snakemake's scheduler keep at most one re-evaluation timer pending; True if installed.

    A Snakemake without the private hook (a later release that reworked its loop) is left as it is.
    """
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:
        return False
    if not hasattr(JobScheduler, "_schedule_reevalutation"):
        return False

    def schedule_once(self, delay: float) -> None:
        if getattr(self, "_reevaluation_pending", False):
            return
        self._reevaluation_pending = True

        def wake() -> None:
            self._reevaluation_pending = False  # before the release: the pass it wakes may start the next one
            self._open_jobs.release()

        threading.Timer(delay, wake).start()

    JobScheduler._schedule_reevalutation = schedule_once
    return True
