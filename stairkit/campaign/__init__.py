"""Campaigns (issue 11, contract §2): grids of planner runs on Ray, resumable results, reports.

A campaign file (:mod:`~stairkit.campaign.spec`) expands into runs
(:mod:`~stairkit.campaign.grid`); :func:`run_campaign` executes them as Ray tasks and
appends each result to ``DIR/runs.jsonl`` (:mod:`~stairkit.campaign.store`);
:func:`write_report` turns the results into the paper's Tables 1-4 and plots.
"""

from stairkit.campaign.engine import CampaignSummary, run_campaign
from stairkit.campaign.grid import RunSpec, expand
from stairkit.campaign.report import write_report
from stairkit.campaign.spec import Budget, Campaign, CampaignError, load_campaign, parse_campaign
from stairkit.campaign.store import RUNS_FILE, RunLog, read_rows

__all__ = [
    "RUNS_FILE",
    "Budget",
    "Campaign",
    "CampaignError",
    "CampaignSummary",
    "RunLog",
    "RunSpec",
    "expand",
    "load_campaign",
    "parse_campaign",
    "read_rows",
    "run_campaign",
    "write_report",
]
