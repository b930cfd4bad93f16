"""``rosie bench scale`` on the smallest sizes: every section's figures, the tables, the
report's shape."""

from __future__ import annotations

import io
import json
from pathlib import Path

from rosie_cli.faces.render import make_console
from rosie_cli.faces.scale_report import bench_scale


def test_the_smallest_scale_bench_reports_every_section(tmp_path: Path) -> None:
    out = io.StringIO()
    report = tmp_path / "scale.json"
    figures = bench_scale(0, report, make_console(out, width=100), sizes=((0,), (10,)),
                          planner=False)
    (rules,) = figures["rules"]
    assert rules["n"] > 0 and 0 < float(rules["decision_ms"]) < 1000  # move's rules
    (objects,) = figures["objects"]
    assert objects["n"] == 10 and objects["believed"] > 0
    assert float(objects["perception_ms"]) > 0 and float(objects["script_s"]) > 0
    assert float(objects["moved_ms"]) > 0
    assert float(objects["decision_ms"]) > 0
    text = out.getvalue()
    assert "Learned rules" in text and "Objects" in text and "not asked for" in text
    assert json.loads(report.read_text(encoding="utf-8")) == json.loads(json.dumps(figures))


def test_the_planner_table_fits_80_columns_with_the_grounding_in_the_report_only() -> None:
    from rosie_cli.faces.scale_report import PLANNER_KEYS, planner_summary, planner_table
    row = dict(zip(PLANNER_KEYS, ("modifiers-kitchen/move-variations#12", 141, 1770.2, 84,
                                  13.8, 7, 7, 3123.4, 812.5), strict=True))
    out = io.StringIO()
    console = make_console(out, width=80)
    console.print(planner_table([row]))
    console.print(planner_summary([row]))
    text = out.getvalue()
    assert "…" not in text and "1770.2" in text and "13.8" in text
    assert "modifiers-kitchen/move" in text and "-variations#12" in text  # folded, not cut
    assert "3123.4" not in text and "812.5" not in text  # in the report, not the table
    # (1770.2 * 141 + 3123.4) / 141 and (13.8 * 84 + 812.5) / 84
    assert "with grounding, 1792 against 23 (76.4x)" in " ".join(text.split())
