#!/usr/bin/env python3
"""CTest style.clang_format: every C and C++ file of the tree is formatted as the repository's
.clang-format says (clang-format --dry-run -Werror). Generated files (include/GL, the generated/
folders) are left out: their layout is the generator's.

Usage: check_format.py SOURCE_DIR [CLANG_FORMAT]
"""
import os
import subprocess
import sys

SUFFIXES = (".c", ".cpp", ".h")
GENERATED = ("include/", "src/api/generated/", "tests/api/generated/")


def tracked_files(root):
    """The files git tracks, or every file below root where it is no git checkout."""
    listed = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True)
    if listed.returncode == 0:
        return listed.stdout.split()
    return [os.path.relpath(os.path.join(folder, name), root) for folder, _, names in os.walk(root)
            for name in names]


def main():
    root = os.path.abspath(sys.argv[1])
    clang_format = sys.argv[2] if len(sys.argv) > 2 else "clang-format"
    files = sorted(f for f in tracked_files(root)
                   if f.endswith(SUFFIXES) and not f.startswith(GENERATED) and not f.startswith("build"))
    result = subprocess.run([clang_format, "--dry-run", "-Werror"] + files, cwd=root, capture_output=True,
                            text=True)
    offending = sorted(set(line.split(":")[0] for line in result.stderr.splitlines() if ": error:" in line))
    for name in offending:
        print("not clang-formatted:", name)
    print(f"{len(files)} files checked, {len(offending)} not formatted (clang-format -i them)")
    return 1 if result.returncode != 0 else 0


if __name__ == "__main__":
    sys.exit(main())
