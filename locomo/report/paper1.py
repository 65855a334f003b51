"""Paper 1 report: Table 1 (guideposts) beside the paper's, training summary, environments,
ablation, COM trajectories (Fig. 8), body gradient (Fig. 10) and snapshot strips."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig
from PIL import Image

from locomo.lake import Dataset
from locomo.learn.guideposts import Guidepost
from locomo.report.document import Document, Figure, Heading, Table, Text
from locomo.report.prerequisites import Prerequisites
from locomo.report.style import label, new_figure, save
from locomo.run_datasets import RunDatasets

REFERENCE = Path(__file__).parent / "reference" / "paper1_table1.csv"
# search runs that are not guided (see stages/search.py): a motion from one is no guided success
OPTIMISER = "optimiser"  # the optimiser fallback (search.optimiser_replays)
BASELINES = ("unguided", "blind", OPTIMISER)
# What build() reads besides the datasets' contents: the training library and the guideposts,
# and each searched environment's evaluation. Checked before anything is simulated.
PREREQUISITES = Prerequisites(stages=("generate", "learn"), stage_pairs=(("search", "evaluate"),))
# Paper 1's robot, named as the paper names it; any other robot by its config (robot.name).
PAPER_ROBOT, PAPER_ROBOT_TITLE = "hoap1", "HOAP-1"


def training_metrics(generate: Dataset) -> dict[str, Any]:
    motions = generate.table("motions")
    n, ok = motions.height, int(motions["success"].sum())
    reasons = motions.group_by("reason").len().sort("reason")
    trained = generate.card["config"]["train_env"]
    return {"dataset_id": generate.id, "n_motions": n, "n_success": ok,
            "chair_height_mm": trained["chair_height_mm"], "slope_deg": trained["slope_deg"],
            "success_rate": round(ok / n, 4) if n else 0.0,
            "reasons": dict(zip(reasons["reason"], reasons["len"], strict=True))}


def environment_metrics(name: str, search: Dataset, evaluate: Dataset,
                        learn: Dataset) -> dict[str, Any]:
    env = search.card["config"]["env"]
    runs = {r["label"]: r for r in search.table("searches").iter_rows(named=True)}
    chosen = search.json("search")
    outcome = evaluate.json("outcome")
    unguided = runs.get("unguided", {})
    blind = runs.get("blind", {})
    optimiser = runs.get(OPTIMISER, {})
    guided = int(chosen.get("guided_nodes", chosen["nodes_expanded"]))
    return {
        "chair_height_mm": env["chair_height_mm"], "slope_deg": env["slope_deg"],
        "success": bool(outcome["success"]), "reason": outcome["reason"],
        # the motion passed and came from a guided search (not the optimiser fallback)
        "guided_success": bool(outcome["success"]) and chosen["run"] not in BASELINES,
        # None where the optimiser did not run (off, or a guided search succeeded)
        "optimiser_success": bool(optimiser["success"]) if optimiser else None,
        "optimiser_replays": int(optimiser["nodes_expanded"]) if optimiser else None,
        "search_run": chosen["run"], "tracked": chosen["tracked"], "skipped": chosen["skipped"],
        "nodes_expanded": int(chosen["nodes_expanded"]),
        "guided_nodes_expanded": guided,
        "unguided_nodes_expanded": int(unguided.get("nodes_expanded", 0)),
        "unguided_success": bool(unguided.get("success", False)),
        "blind_nodes_expanded": int(blind.get("nodes_expanded", 0)),
        "blind_success": bool(blind.get("success", False)),
        "blind_node_budget": blind.get("node_budget"),
        # A failed blind search either ran out of budget or tried every child its limits allow
        # (tries and children per node) without a stand-up: its capped space was exhausted,
        # which says nothing about how many nodes a stand-up would take.
        "blind_space_exhausted": bool(blind) and not blind["success"]
        and not blind["budget_exhausted"],
        "robust_success_rate": outcome.get("robust_success_rate"),
        "robust": {k: {"success": r["success"], "reason": r["reason"]}
                   for k, r in outcome.get("robust", {}).items()},
        "margins": outcome.get("margins", {}),
        "search_s": float(_timing(search, "search_s")[chosen["run"]]),
        "acceptance_s": round(sum(_timing(search, "acceptance_s").values()), 3),
        "search_total_s": round(sum(_timing(search, "search_s").values()), 3),
        "robust_replay_s": _evaluate_timing(evaluate).get("robust_s"),
        "final_body_pitch_deg": outcome["final_body_pitch_deg"],
        "guidepost_dataset_id": learn.id, "search_dataset_id": search.id,
        "evaluate_dataset_id": evaluate.id,
    }


def _timing(search: Dataset, key: str) -> dict[str, float]:
    """A search dataset's wall times by run; schema 4 kept only the search times, flat."""
    timing = search.json("timing")
    if "search_s" not in timing:
        return timing if key == "search_s" else {}
    return timing[key]


def _evaluate_timing(evaluate: Dataset) -> dict[str, float]:
    return evaluate.json("timing") if "timing.json" in evaluate.card["files"] else {}


def build(cfg: DictConfig, datasets: RunDatasets, run_dir: Path
          ) -> tuple[dict[str, Any], Document]:
    learn = datasets.get("learn")
    guideposts = list(learn.json("guideposts")) + [learn.json("target")]
    learning = learn.json("learning")
    searches, evaluations = datasets.environments("search"), datasets.environments("evaluate")
    environments = {name: environment_metrics(name, searches[name], evaluations[name], learn)
                    for name in searches}
    guided = {name: [r for r in searches[name].table("searches").iter_rows(named=True)
                     if r["label"] not in BASELINES] for name in searches}
    ablation = {name: {r["label"]: bool(r["success"]) for r in rows}
                for name, rows in guided.items()}
    # A search can also succeed with every guidepost of it skipped: say which it met.
    ablation_tracked = {name: {r["label"]: r["tracked"] for r in rows if r["success"]}
                        for name, rows in guided.items()}
    # A subset naming a guidepost learning did not give, or marked unusable, is not searched.
    not_searched = {name: [r["label"] for r in rows if not r["nodes_expanded"]]
                    for name, rows in guided.items()}
    metrics = {
        "training": training_metrics(datasets.get("generate")),
        "guideposts": guideposts,
        "guidepost_dataset_id": learn.id,
        "guidepost_consistency": learning["guidepost_consistency"],
        "environments": environments,
        "ablation": ablation,
        "ablation_tracked": ablation_tracked,
        "ablation_not_searched": not_searched,
    }
    robot_name = datasets.get("generate").config["robot"]["name"]  # what the library ran on
    return metrics, document(metrics, learning, evaluations, run_dir, robot_title(robot_name))


def robot_title(robot_name: str) -> str:
    """How the report names the robot: paper 1's name for its own, else the config's name."""
    return PAPER_ROBOT_TITLE if robot_name == PAPER_ROBOT else robot_name


def document(metrics: dict[str, Any], learning: dict[str, Any],
             evaluations: dict[str, Dataset], run_dir: Path, robot: str) -> Document:
    doc = Document(f"Paper 1: {robot} stands up from a chair (concept learning + guided DFS)")
    t = metrics["training"]
    doc.add(Heading("Training library"), Text(
        f"{t['n_motions']} motions executed on the training chair, {t['n_success']} succeeded "
        f"({100 * t['success_rate']:.1f}%). Failure reasons: "
        + ", ".join(f"{k} {v}" for k, v in t["reasons"].items() if k != "success") + "."))
    doc.add(Heading("Table 1: guideposts"), table1(metrics["guideposts"]), Text(
        f"Consistency: {metrics['guidepost_consistency']} successful training motions satisfy "
        "every usable guidepost at once."))
    if all(g["name"] == "GP_F" for g in metrics["guideposts"]):  # e.g. a small library
        doc.add(Text(f"No guidepost could be learned from the {t['n_motions']} training motions "
                     "(no tree leaf qualified); the searches track GP_F alone."))
    doc.add(Heading("Environments"), environment_table(metrics["environments"]))
    doc.add(Heading("Robustness: the motions in held-out perturbed worlds"),
            Text("Each found motion replayed from the seated start in every world of the "
                 "perturbation suite's evaluation set (never used to search or accept); "
                 "`success` above is the nominal outcome."),
            robustness_table(metrics["environments"]),
            margins_table(metrics["environments"]))
    doc.add(Heading("Baselines: guided, library-unguided and blind search"),
            baseline_table(metrics["environments"]))
    doc.add(Heading("Ablation: which guidepost subsets find a stand-up"),
            ablation_table(metrics["ablation"], metrics["ablation_tracked"],
                           metrics["ablation_not_searched"]))
    figures = run_dir / "figures"
    figures.mkdir(parents=True, exist_ok=True)
    ticks = {name: ds.table("ticks") for name, ds in evaluations.items()
             if "ticks" in ds.card.get("rows", {})}
    envs = metrics["environments"]
    chairs = {k: v for k, v in ticks.items() if envs[k]["slope_deg"] == 0}
    if chairs:
        doc.add(Heading("Fig. 8: COM trajectory for different chair heights"),
                Figure("COM_z against COM_x of the generated motions (feet frame)",
                       com_figure(chairs, run_dir)))
    trained_mm = metrics["training"]["chair_height_mm"]
    slopes = {k: v for k, v in ticks.items() if envs[k]["chair_height_mm"] == trained_mm}
    if slopes:
        doc.add(Heading("Fig. 10: body gradient on flat and sloped floors"),
                Figure("Trunk pitch against time of the generated motions",
                       gradient_figure(slopes, run_dir)))
    doc.add(Heading("Snapshots of the generated motions"))
    for name, ds in evaluations.items():
        if "snapshots" in ds.card.get("rows", {}):
            path = strip(ds.table("snapshots"), figures / f"snapshots_{name}.png")
            doc.add(Figure(f"{name}: the generated motion at "
                           + ", ".join(str(v) for v in ds.table("snapshots")["t_ms"]) + " ms",
                           path))
    doc.add(Heading("Trees (J48 text)", 3), *tree_texts(learning["trees_text"]))
    return doc


def tree_texts(trees_text: dict[str, str]) -> list[Text]:
    """One text per learned tree, in time order: the JSON keys are strings, and as text
    "1200" comes before "400"."""
    in_time_order = sorted(trees_text.items(), key=lambda item: int(item[0]))
    return [Text(f"t = {t_ms} ms:\n{text}") for t_ms, text in in_time_order if text]


def guidepost_text(record: dict[str, Any]) -> str:
    """A guidepost record's conditions as Guidepost.describe writes them; GP_F, a point and
    not a leaf, has no leaf statistics."""
    no_leaf = {"accuracy": float("nan"), "support": 0, "successes": 0}
    return Guidepost.from_record(no_leaf | record).describe()


def table1(guideposts: list[dict[str, Any]]) -> Table:
    paper = pl.read_csv(REFERENCE)
    rows = []
    for g in guideposts:
        ours = guidepost_text(g)
        ref = paper.filter(pl.col("guidepost") == g["name"])
        theirs = ", ".join(f"{r['attribute']} {r['op']} {r['value']}" for r in
                           ref.iter_rows(named=True))
        usable = "" if g.get("usable", True) or g["name"] == "GP_F" else \
            f"no: {g.get('unusable_reason')}"
        rows.append([g["name"], g["t_ms"], ours, theirs, g.get("support"), g.get("accuracy"),
                     usable or "yes"])
    return Table("Guideposts learned on the 120 mm chair (ours) beside paper 1's Table 1; an "
                 "unusable one (narrower than the servos can track) is no subgoal of the search",
                 ["guidepost", "t_ms", "ours", "paper", "support", "accuracy", "usable"], rows)


def environment_table(environments: dict[str, dict[str, Any]]) -> Table:
    columns = ["environment", "chair_height_mm", "slope_deg", "success", "search_run",
               "tracked", "skipped", "nodes_expanded", "guided_nodes_expanded",
               "unguided_nodes_expanded", "unguided_success", "search_s", "final_body_pitch_deg"]
    rows = [[name] + [e.get(c) for c in columns[1:]] for name, e in environments.items()]
    return Table("Search and evaluation per environment (guideposts learned once). search_run: "
                 "the search whose motion is reported ('all' guideposts, the ablation subset "
                 "it fell back to, or 'optimiser': the optimiser fallback where every guided "
                 "search failed, not guided); nodes_expanded: that search's nodes (the "
                 "optimiser's: its replays); guided_nodes_expanded: every guided search tried up "
                 "to and including it (all of them where the motion is the optimiser's)",
                 columns, rows)


def robustness_table(environments: dict[str, dict[str, Any]]) -> Table:
    """One row per environment: the robust success rate and each perturbation's outcome."""
    names = list(dict.fromkeys(k for e in environments.values() for k in e["robust"]))

    def cell(r: dict[str, Any] | None) -> str | None:
        return None if r is None else "ok" if r["success"] else r["reason"]

    rows = [[name, e["robust_success_rate"]] + [cell(e["robust"].get(k)) for k in names]
            for name, e in environments.items()]
    return Table("Outcome under each evaluation perturbation (ok, or the failure reason)",
                 ["environment", "robust_success_rate", *names], rows)


def margins_table(environments: dict[str, dict[str, Any]]) -> Table:
    """The nominal replay's success-test margins per environment."""
    keys = list(dict.fromkeys(k for e in environments.values() for k in e["margins"]))
    rows = [[name] + [e["margins"].get(k) for k in keys] for name, e in environments.items()]
    return Table("Nominal margins of the evaluated motions", ["environment", *keys], rows)


def baseline_table(environments: dict[str, dict[str, Any]]) -> Table:
    """Guided (every search tried up to the one the motion came from) against the
    library-unguided search (library moves and envelope, no guideposts) and the blind search
    (joint-space grid only), exactly as measured."""
    columns = ["environment", "guided_success", "guided_nodes", "library_unguided_success",
               "library_unguided_nodes", "optimiser_success", "optimiser_replays",
               "blind_outcome", "blind_nodes", "blind_budget", "blind_over_guided"]
    rows = []
    for name, e in environments.items():
        ratio = e["blind_nodes_expanded"] / e["guided_nodes_expanded"] \
            if e["guided_success"] and e["guided_nodes_expanded"] and e["blind_node_budget"] \
            and not e.get("blind_space_exhausted") else None
        rows.append([name, e["guided_success"], e["guided_nodes_expanded"],
                     e["unguided_success"], e["unguided_nodes_expanded"],
                     e["optimiser_success"], e["optimiser_replays"], _blind_outcome(e),
                     e["blind_nodes_expanded"], e["blind_node_budget"],
                     None if ratio is None else round(ratio, 1)])
    return Table("Nodes (simulated segments and whole-motion replays, nominal and perturbed) "
                 "per search; blind_over_guided >= 10 where guided succeeds is paper 1's claim. "
                 "A motion from the optimiser fallback (optimiser_success; optimiser_replays: "
                 "its replays, each a node; empty where it did not run) is no guided success "
                 "and gets no ratio. "
                 "A blind search that used its budget gives a lower bound; one that pruned every "
                 "child its tries and children per node allow found no stand-up within those "
                 "limits, which bounds nothing (a capped depth-first search is incomplete): no "
                 "ratio is given",
                 columns, rows)


def _blind_outcome(e: dict[str, Any]) -> str:
    if e["blind_node_budget"] is None:  # a search dataset from before the blind baseline
        return "not run"
    if e["blind_success"]:
        return "ok"
    return "none within its limits (inconclusive)" if e.get("blind_space_exhausted") \
        else "budget used (lower bound)"


def ablation_table(ablation: dict[str, dict[str, bool]], tracked: dict[str, dict[str, str]],
                   not_searched: dict[str, list[str]]) -> Table:
    """One cell per environment and subset: no, or yes with the guideposts the motion met."""
    labels = sorted({label for runs in ablation.values() for label in runs})

    def cell(name: str, label: str) -> str | None:
        if label not in ablation[name]:
            return None
        if label in not_searched[name]:
            return "not searched"
        if not ablation[name][label]:
            return "no"
        return f"yes ({tracked[name][label] or 'none met'})"

    rows = [[name] + [cell(name, label) for label in labels] for name in ablation]
    return Table("Stand-up found when tracking only these guideposts (not searched: a subset "
                 "naming a guidepost that is unusable or was not learned; and the guideposts the "
                 "found motion met; the others were skipped)", ["environment", *labels], rows)


def com_figure(ticks: dict[str, pl.DataFrame], run_dir: Path) -> Path:
    """Paper 1 Fig. 8: the COM trajectory (COM_z against COM_x) of each evaluated motion."""
    fig, ax = new_figure(width_in=6.0, height_in=4.5)
    for name, t in sorted(ticks.items()):
        ax.plot(t["com_x_m"], t["com_z_m"], label=name)
    label(ax, "COM_x forward of the ankles", "m", "COM_z above the soles", "m")
    ax.legend()
    return save(fig, run_dir, "fig8_com_trajectory")


def gradient_figure(ticks: dict[str, pl.DataFrame], run_dir: Path) -> Path:
    """Paper 1 Fig. 10: the body gradient (trunk pitch) over time, flat floor and slopes."""
    fig, ax = new_figure(width_in=6.0, height_in=4.0)
    styles = {"chair_120": "-", "slope_+10": "--", "slope_-10": ":"}
    for name, t in sorted(ticks.items()):
        ax.plot(t["timestamp"], np.degrees(t["body_pitch_rad"]), styles.get(name, "-."),
                label=name)
    label(ax, "time", "s", "body gradient: trunk pitch, forward > 0", "deg")
    ax.legend()
    return save(fig, run_dir, "fig10_body_gradient")


def strip(snapshots: pl.DataFrame, path: Path) -> Path:
    frames = [np.asarray(Image.open(io.BytesIO(png)).convert("RGB")) for png in snapshots["png"]]
    Image.fromarray(np.concatenate(frames, axis=1)).save(path)
    return path
