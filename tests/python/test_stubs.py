"""The type stubs (hbird/python/hbird.pyi) and the module agree: every public
name of the module is declared in the stubs, every module-level function or
class declared there exists, and each class's declared members exist."""
import ast
import pathlib

import hbird

STUBS = pathlib.Path(__file__).resolve().parents[2] / "hbird" / "python" / "hbird.pyi"
# Declared only for typing (protocols and dict shapes), not module objects.
TYPING_ONLY = {"Law", "TrialSeries", "CampaignResult"}


def declared():
    tree = ast.parse(STUBS.read_text(encoding="utf-8"))
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body
                                  if isinstance(n, ast.FunctionDef)}
        if isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names, members


def test_every_public_name_is_declared():
    names, _ = declared()
    public = {n for n in dir(hbird) if not n.startswith("_")}
    assert public - names == set(), "missing from hbird.pyi"


def test_every_declared_name_exists():
    names, members = declared()
    for name in names - TYPING_ONLY - {"__version__"}:
        assert hasattr(hbird, name), f"hbird.pyi declares {name}, the module lacks it"
    for cls, methods in members.items():
        if cls in TYPING_ONLY:
            continue
        for method in methods:
            assert hasattr(getattr(hbird, cls), method), f"{cls}.{method}"
