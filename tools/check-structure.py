#!/usr/bin/env python3
"""Fails (exit 1) when the code leaves the shape docs/architecture.md draws.

- No function in core/, plugins/, tools/ or python/ longer than 60 lines, counted from the line of its
  name to its closing brace as universal-ctags reports them (`line:` and `end:`); a lambda
  counts inside its function.
- core/ includes only core headers (varplan/plugin, varplan/pipeline, varplan/kit) and its own
  private headers: never a plugin's or a tool's.
- A plugin includes core's plugin interfaces and kits (never the pipeline), its own headers,
  and the static mesh_loader and xml_document helpers: never another plugin.
"""
import json
import pathlib
import re
import subprocess
import sys

MAX_LINES = 60
ROOT = pathlib.Path(__file__).resolve().parent.parent
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def tracked(*folders):
    """The C++ files git tracks in the folders; every C++ file there outside a checkout."""
    if (ROOT / ".git").exists():
        out = subprocess.run(["git", "-C", str(ROOT), "ls-files", *folders], check=True, capture_output=True,
                             text=True).stdout.split()
    else:
        out = [str(p.relative_to(ROOT)) for f in folders for p in (ROOT / f).rglob("*") if p.is_file()]
    return sorted(f for f in out if f.endswith((".cpp", ".h")))


def long_functions(files):
    tags = subprocess.run(["ctags", "--output-format=json", "--fields=+ne", "--kinds-C++=f", "--languages=C++",
                           "-f", "-", *files], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    problems = []
    for line in tags.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or tag["name"].startswith("__anon") or "end" not in tag:
            continue
        length = tag["end"] - tag["line"] + 1
        if length > MAX_LINES:
            problems.append(f"{tag['path']}:{tag['line']}: {tag['name']} has {length} lines (at most {MAX_LINES})")
    return problems


def include_problems(files, allowed, what):
    problems = []
    for name in files:
        text = (ROOT / name).read_text()
        owner = ROOT / "/".join(pathlib.Path(name).parts[:2])  # core/include, core/src, plugins/<name>
        if name.startswith("core/"):
            owner = ROOT / "core"
        for header in INCLUDE.findall(text):
            local = ((ROOT / name).parent / header).resolve()
            inside = local.exists() and local.is_relative_to(owner.resolve())
            if not allowed(name, header, inside):
                problems.append(f"{name}: includes \"{header}\" ({what})")
    return problems


def core_allows(_, header, local):
    return local or re.match(r"varplan/(plugin|pipeline|kit)/", header) is not None


def plugin_allows(name, header, local):
    if local:
        return True
    if re.match(r"varplan/(plugin|kit)/", header):
        return True
    helpers = {
        "mesh_loader.h": ("fcl", "bullet", "spheres", "urdf", "mesh_loader", "mesh_slabs"),
        "cache_file.h": ("spheres", "mesh_loader"),  # the mesh_loader helper's cache files
        "xml_document.h": ("spheres", "urdf", "xml_document"),
        "hull_reduction.h": ("fcl", "bullet", "hull_reduction"),
        "mesh_slabs.h": ("fcl", "bullet", "mesh_slabs"),
        "slab_cache.h": ("fcl", "bullet", "mesh_slabs"),
    }
    return name.split("/")[1] in helpers.get(header, ())


def self_test():
    """The checker itself: a tree with one of each violation must give exactly those."""
    import tempfile
    global ROOT
    with tempfile.TemporaryDirectory() as folder:
        ROOT = pathlib.Path(folder)
        files = {
            "core/src/long.cpp": "int f() {\n" + "  int a = 0;\n" * 60 + "  return 0;\n}\n",
            "core/src/short.cpp": "int g() {\n" + "  int a = 0;\n" * 57 + "  return 0;\n}\n",
            "core/src/tool.cpp": '#include "varplan/commands.h"\n#include "varplan/plugin/errors.h"\n',
            "plugins/a/a.cpp": '#include "a.h"\n#include "../b/b.h"\n#include "varplan/pipeline/planner.h"\n',
            "plugins/a/a.h": "",
            "plugins/b/b.h": "",
        }
        for name, text in files.items():
            (ROOT / name).parent.mkdir(parents=True, exist_ok=True)
            (ROOT / name).write_text(text)
        found = problems()
    expected = ["long.cpp:1: f has 63 lines", '"varplan/commands.h"', '"../b/b.h"', '"varplan/pipeline/planner.h"']
    missing = [e for e in expected if not any(e in p for p in found)]
    if missing or len(found) != len(expected):
        print("check-structure: self-test failed; found:", *found, sep="\n  ")
        return 1
    print(f"check-structure: self-test found the {len(expected)} planted problems")
    return 0


def problems():
    core, plugins = tracked("core"), tracked("plugins")
    found = long_functions(tracked("core", "plugins", "tools", "python"))
    found += include_problems(core, core_allows, "core includes only core headers")
    found += include_problems(plugins, plugin_allows, "a plugin includes core's interfaces and kits only")
    return found


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    found = problems()
    for p in found:
        print("check-structure: " + p)
    print(f"check-structure: {len(found)} problems")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
