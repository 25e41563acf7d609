#!/usr/bin/env python3
"""Fails (exit 1) when the code leaves the shape docs/architecture.md draws.

- No function in core/, plugins/ or tools/ longer than 60 lines, counted from the line of its
  name to its closing brace as universal-ctags reports them (`line:` and `end:`); a lambda
  counts inside its function.
- core/ includes only core headers (varplan/plugin, varplan/pipeline, varplan/kit) and its own
  private headers: never a plugin's or a tool's.
- A plugin includes core's plugin interfaces and kits (never the pipeline), its own headers,
  and the static mesh_loader helper: never another plugin.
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
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", *folders], check=True, capture_output=True,
                         text=True).stdout.split()
    return [f for f in out if f.endswith((".cpp", ".h"))]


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
        for header in INCLUDE.findall(text):
            local = (ROOT / name).parent / header
            if not allowed(name, header, local.exists()):
                problems.append(f"{name}: includes \"{header}\" ({what})")
    return problems


def core_allows(_, header, local):
    return local or re.match(r"varplan/(plugin|pipeline|kit)/", header) is not None


def plugin_allows(name, header, local):
    if local:
        return True
    if re.match(r"varplan/(plugin|kit)/", header):
        return True
    return header == "mesh_loader.h" and name.split("/")[1] in ("fcl", "bullet", "urdf", "mesh_loader")


def main():
    core, plugins = tracked("core"), tracked("plugins")
    problems = long_functions(tracked("core", "plugins", "tools"))
    problems += include_problems(core, core_allows, "core includes only core headers")
    problems += include_problems(plugins, plugin_allows, "a plugin includes core's interfaces and kits only")
    for p in problems:
        print("check-structure: " + p)
    print(f"check-structure: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
