#!/usr/bin/python3
"""Write type stubs (_robossis.pyi) for the compiled robossis._robossis module from pybind11's signatures.

Usage: gen_stubs.py <package-parent-dir> <output.pyi>   (run after the extension is built; CMake does it)
"""
import importlib
import inspect
import re
import sys

HEADER = '"""Type stubs for robossis._robossis (generated from the pybind11 signatures by tools/gen_stubs.py)."""\n' \
         "from typing import Any, overload\n\nimport numpy\n\n"


def clean(sig):
    sig = sig.replace("robossis._robossis.", "")
    sig = re.sub(r"numpy\.ndarray\[[^\]]*\](\])?", "numpy.ndarray", sig)
    sig = re.sub(r"= <[^>]*>", "= ...", sig)  # default values pybind11 prints as <...>
    sig = re.sub(r"=\s*DeviceState\.\w+", "= ...", sig)
    return sig


def signatures(name, doc):
    if not doc:
        return [f"{name}(*args, **kwargs) -> Any"]
    lines = doc.splitlines()
    sigs = [re.sub(r"^\d+\.\s*", "", l) for l in lines if re.match(rf"^(\d+\.\s*)?{re.escape(name)}\(", l)]
    return sigs or [f"{name}(*args, **kwargs) -> Any"]


def docline(obj):
    doc = inspect.getdoc(obj) or ""
    body = [l for l in doc.splitlines() if l.strip() and not re.match(r"^(\d+\.\s*)?\w+\(.*\)( -> .*)?$", l)]
    return body[0].replace('"""', "'") if body else ""


def emit_function(out, name, fn, indent=""):
    sigs = signatures(name, fn.__doc__)
    for s in sigs:
        if len(sigs) > 1:
            out.append(f"{indent}@overload")
        d = docline(fn)
        out.append(f"{indent}def {clean(s)}:" + (f'\n{indent}    """{d}"""' if d else " ..."))


def main():
    sys.path.insert(0, sys.argv[1])
    mod = importlib.import_module("robossis._robossis")
    out = [HEADER]
    for name, obj in sorted(vars(mod).items()):
        if name.startswith("__"):
            continue
        if inspect.isclass(obj):
            bases = [b.__name__ for b in obj.__bases__ if b.__module__ == mod.__name__]
            out.append(f"class {name}({', '.join(bases)}):" if bases else f"class {name}:")
            d = docline(obj)
            if d:
                out.append(f'    """{d}"""')
            members = [(k, v) for k, v in vars(obj).items() if not k.startswith("_") or k in ("__init__", "__mul__", "__len__")]
            if hasattr(obj, "__members__"):  # pybind11 enum
                for k in obj.__members__:
                    out.append(f"    {k}: {name}")
                out.append("    def __int__(self) -> int: ...")
                out.append("")
                continue
            for k, v in members:
                if isinstance(v, property):
                    ann = "Any"
                    if v.fget is not None and v.fget.__doc__:
                        m = re.search(r"\) -> (.*)$", v.fget.__doc__.splitlines()[0])
                        ann = clean(m.group(1)) if m else "Any"
                    out.append("    @property")
                    out.append(f"    def {k}(self) -> {ann}: ...")
                elif callable(v) and v.__class__.__name__ in ("instancemethod", "builtin_function_or_method"):
                    emit_function(out, k, v, "    ")
                elif isinstance(v, staticmethod) or v.__class__.__name__ == "staticmethod":
                    out.append("    @staticmethod")
                    emit_function(out, k, v.__func__, "    ")
                elif callable(v):
                    emit_function(out, k, v, "    ")
            out.append("")
        elif callable(obj):
            emit_function(out, name, obj)
            out.append("")
        elif isinstance(obj, (int, float, str)):
            out.append(f"{name}: {type(obj).__name__}")
    out.append("")
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()
