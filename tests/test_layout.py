"""Tests of the package's layout: one-way imports, module sizes, documented API."""

import ast
from pathlib import Path

import pytest

import bouncing
import bouncing.solvers

PACKAGE = Path(bouncing.__file__).parent
MODULES = sorted(p for p in PACKAGE.rglob("*.py"))

#: Layers from the bottom; a module may import its own layer and those below.
#: The library is every layer below ``book``: none of it imports the book.
LAYERS = [
    {"_validation", "_parallel", "_imports", "diskcache"},
    {"models"},
    {"modal"},
    {"trajectory"},
    {"solvers", "events"},
    {"analytic", "spectrum", "measures", "sweep", "damping", "lyapunov", "criteria", "orbits"},
    {"maps", "plotting"},
    {"book"},
    {"cli", "__init__", "__main__"},
]


def _unit(path: Path) -> str:
    """The top-level unit of a module: its subpackage or module name."""
    return path.relative_to(PACKAGE).parts[0].removesuffix(".py")


def _layer(unit: str) -> int:
    return next(i for i, names in enumerate(LAYERS) if unit in names)


def _imports(path: Path) -> set:
    """Units of the package a module imports (relative imports resolved)."""
    tree = ast.parse(path.read_text())
    rel = path.relative_to(PACKAGE).parts[:-1]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = list(rel[: len(rel) - node.level + 1])
            parts = base + (node.module.split(".") if node.module else [])
            if parts:
                out.add(parts[0].removesuffix(".py"))
            else:  # "from . import x" at the package root
                out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("bouncing"):
            parts = node.module.split(".")
            out.add(parts[1] if len(parts) > 1 else node.names[0].name)
    return out


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_flow_down_the_layers(path):
    """No module imports from a layer above its own."""
    unit = _unit(path)
    if unit in ("__init__", "__main__"):
        return
    for other in _imports(path) - {unit}:
        assert _layer(other) <= _layer(unit), f"{unit} imports {other} from a higher layer"


@pytest.mark.parametrize(
    "path",
    [p for p in MODULES if _unit(p) not in ("book", "cli", "__init__", "__main__")],
    ids=lambda p: str(p.relative_to(PACKAGE)),
)
def test_no_library_module_imports_the_book(path):
    """The library (every module outside ``bouncing/book/`` but the command line) never
    imports the book's layer, not even inside a function."""
    assert "book" not in _imports(path), f"{path.relative_to(PACKAGE)} imports bouncing.book"


def test_every_unit_has_a_layer():
    """Every module and subpackage of the package sits in one layer."""
    units = {_unit(p) for p in MODULES}
    placed = set().union(*LAYERS)
    assert units <= placed, sorted(units - placed)


def _method_compares(path: Path) -> list:
    """Lines where a solver's name is compared with something (``==``, ``!=``, ``in``)."""
    names = set(bouncing.solvers.SOLVERS)
    hits = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.Compare):
            continue
        for side in [node.left, *node.comparators]:
            consts = [side] if isinstance(side, ast.Constant) else getattr(side, "elts", [])
            if any(isinstance(c, ast.Constant) and c.value in names for c in consts):
                hits.append(node.lineno)
    return hits


@pytest.mark.parametrize(
    "path",
    [p for p in MODULES if _unit(p) != "solvers"],
    ids=lambda p: str(p.relative_to(PACKAGE)),
)
def test_no_method_name_compared_outside_the_solvers(path):
    """Outside ``solvers/`` a method is chosen by asking its Solver, never by its name."""
    assert _method_compares(path) == [], f"{path.name}: lines {_method_compares(path)}"


def test_the_method_compare_check_finds_a_compare(tmp_path):
    """The check above flags ``method == "rk4"`` and ``m in ("exact", "rk4")``."""
    f = tmp_path / "m.py"
    f.write_text('a = method == "rk4"\nb = m in ("exact", "rk4")\nc = x == "rk"\n')
    assert _method_compares(f) == [1, 2]


def _dof_compares(path: Path) -> list:
    """Lines branching on a number of degrees of freedom (``s.dof == 1``, ``dof != 2``)."""
    hits = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.Compare):
            continue
        sides = [node.left, *node.comparators]
        names_dof = any(
            (isinstance(side, ast.Attribute) and side.attr == "dof")
            or (isinstance(side, ast.Name) and side.id == "dof")
            for side in sides
        )
        if names_dof and any(isinstance(side, ast.Constant) for side in sides):
            hits.append(node.lineno)
    return hits


@pytest.mark.parametrize(
    "path",
    [p for p in MODULES if not p.name.endswith("_kernels.py")],
    ids=lambda p: str(p.relative_to(PACKAGE)),
)
def test_one_and_two_dof_differ_through_the_system(path):
    """No ``dof ==`` branch: the systems' methods carry the difference (compiled
    kernels, which cannot call them, take ``dof`` as a number)."""
    assert _dof_compares(path) == [], f"{path.name}: lines {_dof_compares(path)}"


def test_the_dof_check_finds_a_branch(tmp_path):
    """The check above flags ``s.dof == 1`` and ``dof != 2``, not a length check."""
    f = tmp_path / "d.py"
    f.write_text("a = s.dof == 1\nb = dof != 2\nc = len(x) != dof\n")
    assert _dof_compares(f) == [1, 2]


def _own_finite_checks(path: Path) -> list:
    """Lines of an ``if`` that tests ``isfinite`` and raises ``ValueError`` (an argument check)."""
    hits = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.If):
            continue
        tests_finite = any(
            isinstance(n, ast.Attribute) and n.attr == "isfinite" for n in ast.walk(node.test)
        )
        raises = any(
            isinstance(n, ast.Raise)
            and isinstance(n.exc, ast.Call)
            and getattr(n.exc.func, "id", None) == "ValueError"
            for stmt in node.body
            for n in ast.walk(stmt)
        )
        if tests_finite and raises:
            hits.append(node.lineno)
    return hits


#: Finite checks that are not of an argument (allowed, with the reason).
OWN_FINITE_CHECKS = {
    "orbits/periodic.py": "Newton's own iterate diverging, not a caller's value",
}


@pytest.mark.parametrize(
    "path",
    [p for p in MODULES if p.name != "_validation.py"],
    ids=lambda p: str(p.relative_to(PACKAGE)),
)
def test_arrays_are_checked_by_the_one_array_check(path):
    """Outside ``_validation`` no module refuses a non-finite argument itself."""
    hits = _own_finite_checks(path)
    if str(path.relative_to(PACKAGE)) in OWN_FINITE_CHECKS:
        assert len(hits) == 1  # that one, and no other
    else:
        assert hits == [], f"{path.name}: lines {hits}"


def test_the_finite_check_finds_an_own_check(tmp_path):
    """The check above flags ``if not np.all(np.isfinite(a)): raise ValueError(...)``."""
    f = tmp_path / "m.py"
    f.write_text(
        "if not np.all(np.isfinite(a)):\n    raise ValueError('a')\n"
        "if not math.isfinite(b):\n    b = 0.0\n"
    )
    assert _own_finite_checks(f) == [1]


CHAPTERS = PACKAGE / "book" / "chapters"


def _page_imports(path: Path) -> set:
    """The pages (modules or subpackages of ``book/chapters``) a page module imports."""
    rel = path.relative_to(CHAPTERS).parts[:-1]  # () for a page module, (page,) inside one
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            up = node.level - 1  # levels above the module's own package
            if up > len(rel):
                continue  # leaves book/chapters
            parts = list(rel[: len(rel) - up]) + (node.module.split(".") if node.module else [])
            if parts:
                out.add(parts[0])
            else:
                out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith(
            "bouncing.book.chapters."
        ):
            out.add(node.module.split(".")[3])
    return out


@pytest.mark.parametrize(
    "path",
    [p for p in CHAPTERS.rglob("*.py") if p != CHAPTERS / "__init__.py"],
    ids=lambda p: str(p.relative_to(CHAPTERS)),
)
def test_no_page_imports_another(path):
    """What two pages share lives below them, not in a page; a page's parts import each other."""
    page = path.relative_to(CHAPTERS).parts[0].removesuffix(".py")
    assert _page_imports(path) - {page} == set(), path


def test_the_page_check_finds_an_import(tmp_path):
    """The check above flags ``from .beyond import x`` in a page module and ``from ..beyond``
    inside a page package, and allows ``from .analyses import x`` there."""
    page = tmp_path / "chapters"
    (page / "orbits").mkdir(parents=True)
    (page / "chapter2.py").write_text("from .beyond import x\nfrom ..comparisons import y\n")
    (page / "orbits" / "tables.py").write_text("from .diagrams import a\nfrom ..beyond import b\n")
    global CHAPTERS
    saved, CHAPTERS = CHAPTERS, page
    try:
        assert _page_imports(page / "chapter2.py") == {"beyond"}
        assert _page_imports(page / "orbits" / "tables.py") == {"orbits", "beyond"}
    finally:
        CHAPTERS = saved


def test_notebooks_build_no_tables():
    """A page's tables are built in its module: no notebook cell calls ``Table(``."""
    import json

    for nb in sorted((PACKAGE.parent / "book").glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        code = ["".join(c["source"]) for c in cells if c["cell_type"] == "code"]
        assert not any("Table(" in src for src in code), nb.name


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_module_over_400_lines(path):
    """Every module stays under 400 lines."""
    n = len(path.read_text().splitlines())
    assert n <= 400, f"{n} lines"


def _public_defs():
    for path in MODULES:
        rel = path.relative_to(PACKAGE)
        if any(part.startswith("_") and part != "__init__.py" for part in rel.parts):
            continue
        tree = ast.parse(path.read_text())
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
                yield rel, node, None
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                for item in node.body:
                    if not isinstance(item, ast.FunctionDef) or item.name.startswith("_"):
                        continue
                    if "property" not in {getattr(d, "id", None) for d in item.decorator_list}:
                        yield rel, item, node.name


@pytest.mark.parametrize(
    "rel, node, owner",
    list(_public_defs()),
    ids=lambda x: x.name if isinstance(x, ast.AST) else (str(x) if x else ""),
)
def test_public_definitions_have_numpydoc_sections(rel, node, owner):
    """Every public class documents its Parameters or Attributes; every public
    function and method its Parameters (when it takes any) and Returns."""
    doc = ast.get_docstring(node) or ""
    if isinstance(node, ast.ClassDef):
        assert "Parameters\n" in doc or "Attributes\n" in doc, f"{rel}: {node.name}"
        return
    args = [a.arg for a in node.args.args + node.args.kwonlyargs if a.arg not in ("self", "cls")]
    assert "Returns\n" in doc, f"{rel}: {owner or ''}.{node.name} has no Returns section"
    if args:
        assert "Parameters\n" in doc, f"{rel}: {owner or ''}.{node.name} has no Parameters section"


def test_public_api_is_exported():
    """The top-level API names the systems, solvers, analyses and the registry."""
    for name in (
        "OneDOF", "TwoDOF", "simulate", "integrate", "Trajectory", "natural_frequencies",
        "lyapunov_exponents", "LyapunovResult", "sweep", "phase_plane_measures", "SOLVERS",
        "book",
    ):  # fmt: skip
        assert name in bouncing.__all__ and hasattr(bouncing, name), name
    assert set(bouncing.solvers.SOLVERS) == {"rk4", "exact"}
