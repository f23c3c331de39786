"""The documented surface of robossis._robossis: every public function, method and property has a docstring
of its own (not pybind11's default nor a bare signature), and the generated type stub _robossis.pyi (next to
the imported package, written by tools/gen_stubs.py at build time) parses, covers the module, and imports or
defines every name its annotations, decorators and base classes use."""
import ast
import builtins
import importlib
import importlib.util
import inspect
import pathlib
import re

import pytest

import robossis as rb

MODULE = rb._robossis
STUB = pathlib.Path(rb.__file__).resolve().parent / "_robossis.pyi"

# Dunder methods the module defines on purpose; __repr__ and the enum/pickle plumbing are pybind11's.
CHECKED_DUNDERS = {"__init__", "__len__", "__mul__", "__call__", "__iter__", "__getitem__", "__contains__"}
# pybind11's enum machinery, identical for every enum: the members' own docstrings are checked instead.
ENUM_PLUMBING = {"__init__", "name", "value"}
PYBIND11_DEFAULT_DOCS = ("Initialize self.", "See help(type(self))")


def doc_body(name, doc):
    """The docstring without the signature lines pybind11 prepends ("name(...) -> T", "(arg0: T) -> U")."""
    sig = re.compile(rf"^(\d+\.\s*)?({re.escape(name)})?\(.*\)(\s*->\s*.*)?$")
    lines = [l for l in (doc or "").splitlines() if not sig.match(l.strip()) and l.strip() != "Overloaded function."]
    return "\n".join(lines).strip()


def missing_doc(name, doc):
    body = doc_body(name, doc)
    return not body or any(d in body for d in PYBIND11_DEFAULT_DOCS)


def is_pybind_function(v):
    return type(v).__name__ in ("instancemethod", "builtin_function_or_method")


def is_enum(cls):
    return hasattr(cls, "__members__")


def public_classes():
    return [(n, o) for n, o in sorted(vars(MODULE).items()) if not n.startswith("_") and inspect.isclass(o)]


def public_functions():
    return [(n, o) for n, o in sorted(vars(MODULE).items())
            if not n.startswith("_") and not inspect.isclass(o) and callable(o)]


def class_members(cls):
    """(name, kind, object) of the members the module defines on a class; kind: method, static, property."""
    for k, v in vars(cls).items():
        if k.startswith("_") and k not in CHECKED_DUNDERS:
            continue
        if is_enum(cls) and k in ENUM_PLUMBING:
            continue
        if isinstance(v, property):
            yield k, "property", v
        elif isinstance(v, staticmethod):
            yield k, "static", v.__func__
        elif is_pybind_function(v):  # not a slot wrapper: a class without a constructor keeps object's
            yield k, "method", v


# ---- (a) docstrings --------------------------------------------------------------------------------------


def test_every_class_has_a_docstring():
    missing = [n for n, c in public_classes() if not (c.__doc__ or "").strip()]
    assert not missing, f"classes without a docstring: {missing}"


def test_every_function_has_a_docstring():
    missing = [n for n, f in public_functions() if missing_doc(n, f.__doc__)]
    assert not missing, f"functions without a docstring: {missing}"


def test_every_method_has_a_docstring():
    missing = [f"{n}.{k}: {f.__doc__!r}" for n, c in public_classes() for k, kind, f in class_members(c)
               if kind != "property" and missing_doc(k, f.__doc__)]
    assert not missing, "methods without a docstring:\n" + "\n".join(missing)


def test_every_property_has_a_docstring():
    missing = []
    for n, c in public_classes():
        for k, kind, p in class_members(c):
            if kind != "property" or not missing_doc(k, p.__doc__):
                continue
            # CPython <= 3.11 drops the docstring of a property subclass without __dict__, which is what a
            # pybind11 static property is (pybind11 issue #3815): such a property is documented in its class.
            if type(p).__name__ == "pybind11_static_property" and re.search(rf"\b{k}\b", c.__doc__ or ""):
                continue
            missing.append(f"{n}.{k}")
    assert not missing, f"properties without a docstring: {missing}"


def test_every_enum_member_has_a_docstring():
    missing = [f"{n}.{member}" for n, c in public_classes() if is_enum(c)
               for member, (_, doc) in vars(c)["__entries"].items() if not (doc or "").strip()]
    assert not missing, f"enum members without a docstring: {missing}"


def test_the_checks_see_undocumented_members():
    # The filters above must not hide pybind11's defaults: a bare signature and "Initialize self" count as missing.
    assert missing_doc("f", "f(self: X, a: int) -> None\n")
    assert missing_doc("x", "(arg0: X) -> float\n")
    assert missing_doc("__init__", "Initialize self.  See help(type(self)) for accurate signature.")
    assert not missing_doc("f", "f(self: X) -> None\n\nDoes f [m].\n")
    assert sum(1 for _, c in public_classes() for _ in class_members(c)) > 300


# ---- (b), (c) the stub -----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def stub():
    assert STUB.is_file(), f"{STUB} is missing: the build writes it next to the extension (tools/gen_stubs.py)"
    text = STUB.read_text()
    try:
        return ast.parse(text, filename=str(STUB))
    except SyntaxError as e:
        pytest.fail(f"{STUB} does not parse: {e}")


def test_stub_parses(stub):
    assert isinstance(stub, ast.Module) and stub.body


def imported(stub):
    """Names the stub binds by import, the modules it imports, and every top-level definition."""
    names, modules, problems = set(), set(), []
    for node in stub.body:
        if isinstance(node, ast.Import):
            for a in node.names:
                modules.add(a.name)
                names.add(a.asname or a.name.split(".")[0])
        elif isinstance(node, ast.ImportFrom):
            mod = importlib.import_module(node.module)
            for a in node.names:
                names.add(a.asname or a.name)
                if not hasattr(mod, a.name):
                    problems.append(f"from {node.module} import {a.name}: {node.module} has no {a.name}")
        elif isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return names, modules, problems


def dotted(node):
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        return [node.id] + list(reversed(parts))
    return None


def is_module(name):
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):
        return False


def type_expressions(stub):
    """(where, expression, names local to the enclosing class) of every annotation, decorator and base."""
    def walk(body, scope, local):
        for node in body:
            if isinstance(node, ast.ClassDef):
                for b in node.bases:
                    yield f"{scope}{node.name} (base)", b, set()
                inner = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
                yield from walk(node.body, f"{scope}{node.name}.", inner)
            elif isinstance(node, ast.FunctionDef):
                where = f"{scope}{node.name}"
                for d in node.decorator_list:
                    yield f"{where} (decorator)", d, local
                a = node.args
                for arg in a.posonlyargs + a.args + a.kwonlyargs + [x for x in (a.vararg, a.kwarg) if x]:
                    if arg.annotation is not None:
                        yield f"{where}({arg.arg})", arg.annotation, set()
                if node.returns is not None:
                    yield f"{where} (return)", node.returns, set()
            elif isinstance(node, ast.AnnAssign):
                yield f"{scope}{ast.unparse(node.target)}", node.annotation, set()

    yield from walk(stub.body, "", set())


def test_stub_imports_or_defines_every_name_it_uses(stub):
    names, modules, problems = imported(stub)
    for where, node, local in type_expressions(stub):
        for sub in ast.walk(node):
            if isinstance(sub, ast.Constant) and isinstance(sub.value, str):  # a string annotation
                problems.append(f"{where}: string annotation {sub.value!r} (write the type itself)")
            elif isinstance(sub, ast.Name):
                if sub.id not in names and sub.id not in local and not hasattr(builtins, sub.id):
                    problems.append(f"{where}: {sub.id} is neither imported nor defined")
            elif isinstance(sub, ast.Attribute):
                chain = dotted(sub)
                if not chain or chain[0] not in names or chain[0] in local:
                    continue
                # numpy.typing.ArrayLike needs `import numpy.typing`, not only `import numpy`.
                for k in range(2, len(chain)):
                    prefix = ".".join(chain[:k])
                    if is_module(prefix) and prefix not in modules:
                        problems.append(f"{where}: uses {'.'.join(chain)} without `import {prefix}`")
                if chain[0] in modules:
                    owner = ".".join(chain[:-1])
                    if is_module(owner) and not hasattr(importlib.import_module(owner), chain[-1]):
                        problems.append(f"{where}: {owner} has no {chain[-1]}")
    assert not problems, "\n".join(sorted(set(problems)))


def test_stub_covers_the_module(stub):
    top = {n.name: n for n in stub.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    top.update({n.target.id: n for n in stub.body if isinstance(n, ast.AnnAssign)})
    missing = [n for n in dir(MODULE) if not n.startswith("_") and n not in top]
    for n, c in public_classes():
        if isinstance(top.get(n), ast.ClassDef):
            body = {getattr(m, "name", None) or getattr(getattr(m, "target", None), "id", None) for m in top[n].body}
            missing += [f"{n}.{k}" for k, _, _ in class_members(c) if k not in body]
    assert not missing, f"in the module but not in {STUB.name} (a stale stub?): {missing}"


def test_stub_types_array_parameters(stub):
    # pybind11 prints the bindings' py::object parameters as `object`; the stub gives them their type.
    untyped = []
    for where, node, _ in type_expressions(stub):
        if "(" in where and not where.endswith("(return)") and isinstance(node, ast.Name) and node.id == "object":
            untyped.append(where)
    assert not untyped, f"parameters typed `object`: {untyped}"
    text = STUB.read_text()
    assert "def ik(self, position: numpy.typing.ArrayLike, rotation: numpy.typing.ArrayLike) -> IkResult" in text
    assert "position: Optional[numpy.typing.ArrayLike]" in text


def test_stub_passes_mypy(tmp_path):
    api = pytest.importorskip("mypy.api", reason="mypy is not installed (Debian: python3-mypy)")
    out, err, status = api.run(["--no-incremental", "--cache-dir", str(tmp_path), str(STUB)])
    assert status == 0, out + err
