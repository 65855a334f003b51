"""J48's text form of a tree, character for character.

J48 writes thresholds with at most 6 decimals (Java's DecimalFormat, half-up on the exact binary
value, trailing zeros dropped, "-0" for small negatives) and leaf counts rounded to 2 decimals
and then printed as a Java double ("50.0", "2.33", "1.0E7").
"""

from __future__ import annotations

from collections.abc import Sequence
from decimal import ROUND_HALF_UP, Decimal

import numpy as np

from locomo.learn.c45_stats import gr, max_class
from locomo.learn.tree import LearnedTree, as_learned_tree

INDENT = "|   "
HEADER_RULE = "------------------"


def threshold_text(value: float) -> str:
    """A threshold as J48 prints it (Weka's Utils.doubleToString(value, 6))."""
    rounded = Decimal(value).quantize(Decimal("0.000001"), rounding=ROUND_HALF_UP)
    text = format(rounded, "f")
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    if text in ("0", "-0"):
        # DecimalFormat keeps the sign of a negative value that rounds to zero.
        return "-0" if np.signbit(value) else "0"
    return text


def java_double_text(value: float) -> str:
    """Java's Double.toString: plain between 1e-3 and 1e7, else d.dddE±n."""
    if value == 0:
        return "-0.0" if np.signbit(value) else "0.0"
    if 1e-3 <= abs(value) < 1e7:
        return repr(float(value))
    sign, digits, exponent = Decimal(repr(float(value))).normalize().as_tuple()
    shown = "".join(str(digit) for digit in digits)
    power = exponent + len(shown) - 1
    mantissa = shown[0] + "." + (shown[1:] or "0")
    return ("-" if sign else "") + mantissa + "E" + str(power)


def count_text(value: float) -> str:
    """A case count as J48 prints it (Utils.roundDouble(value, 2), then a Java double)."""
    return java_double_text(float(np.rint(value * 100.0) / 100.0))


def _label_text(tree: LearnedTree, node_id: int) -> str:
    node = tree.nodes[node_id]
    counts = np.array(node.class_counts, dtype=float)
    total = float(counts.sum())
    label = str(tree.classes[tree.label_index(node_id)])
    # J48 counts errors at a leaf against the leaf's own majority (0 for an empty leaf).
    wrong = total - float(counts[max_class(counts)]) if gr(total, 0.0) else 0.0
    text = f"{label} ({count_text(total)}"
    if gr(wrong, 0.0):
        text += f"/{count_text(wrong)}"
    return text + ")"


def _edge_text(tree: LearnedTree, node_id: int, branch: int, names: Sequence[str]) -> str:
    node = tree.nodes[node_id]
    name = names[tree.feature_names.index(str(node.attr))]
    if node.categories is not None:
        return f"{name} = {node.categories[branch]}"
    symbol = "<=" if branch == 0 else ">"
    return f"{name} {symbol} {threshold_text(float(node.threshold))}"


def _tree_lines(tree: LearnedTree, names: Sequence[str]) -> list[str]:
    if tree.nodes[0].is_leaf:
        return [": " + _label_text(tree, 0)]
    lines: list[str] = []
    stack = [(0, 0, branch) for branch in reversed(range(len(tree.nodes[0].children)))]
    while stack:
        node_id, depth, branch = stack.pop()
        child = tree.nodes[tree.nodes[node_id].children[branch]]
        line = INDENT * depth + _edge_text(tree, node_id, branch, names)
        if child.is_leaf:
            lines.append(line + ": " + _label_text(tree, child.node_id))
            continue
        lines.append(line)
        stack.extend(
            (child.node_id, depth + 1, sub) for sub in reversed(range(len(child.children)))
        )
    return lines


def export_text(model: object, feature_names: Sequence[str] | None = None) -> str:
    """The tree as J48 prints it: its lines, then the leaf and node counts.

    `model` is a fitted C45Classifier, CartClassifier or a LearnedTree; `feature_names` rename
    the attributes (one name per attribute, in the fitted order).
    """
    tree = as_learned_tree(model)
    names = tree.feature_names
    if feature_names is not None:
        names = [str(name) for name in feature_names]
        if len(names) != len(tree.features):
            raise ValueError(
                f"{len(names)} feature_names given for {len(tree.features)} attributes"
            )
    body = "\n".join(_tree_lines(tree, names))
    return (
        f"{body}\n\nNumber of Leaves  : \t{tree.n_leaves}\n"
        f"\nSize of the tree : \t{tree.size}\n"
    )


def j48_text(model: object, feature_names: Sequence[str] | None = None) -> str:
    """J48's whole model block, from `J48 pruned tree` (or `unpruned`) to `Size of the tree`."""
    tree = as_learned_tree(model)
    kind = "unpruned" if tree.params.get("unpruned") else "pruned"
    gap = "" if tree.nodes[0].is_leaf else "\n"
    return f"J48 {kind} tree\n{HEADER_RULE}\n{gap}" + export_text(tree, feature_names)
