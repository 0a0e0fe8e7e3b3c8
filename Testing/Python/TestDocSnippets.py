# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The code shown in the documentation is the code that is tested.

    TestDocSnippets.py --cpp docs/api-cxx.md Examples/Cxx/ObscuranceApiTour.cxx
        every ```cpp block of the document must be one of the source's snippets (the lines
        between "// doc:begin NAME" and "// doc:end", their common indentation removed);
        the program itself is compiled and run by another test.
    TestDocSnippets.py --python docs/api-python.md
        every ```python block of the document runs, each in a fresh namespace, in its own
        scratch folder; a block that raises fails the test.

Fails when the document has no block of that language.
"""
import argparse
import os
import re
import sys
import tempfile
import textwrap
import traceback


def blocks(path, language):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return re.findall(r"^```%s\n(.*?)^```" % language, text, re.S | re.M)


def snippets(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    found = re.findall(r"^[ ]*// doc:begin [^\n]*\n(.*?)^[ ]*// doc:end", text, re.S | re.M)
    return [textwrap.dedent(s) for s in found]


def check_cpp(doc, source):
    shown = blocks(doc, "cpp")
    known = snippets(source)
    if not shown:
        print("FAILED: %s has no ```cpp block" % doc)
        return 1
    missing = [b for b in shown if b not in known]
    for b in missing:
        print("FAILED: this block of %s is not a snippet of %s (update one or the other):\n%s"
              % (doc, source, b))
    print("%d of %d C++ blocks match %s" % (len(shown) - len(missing), len(shown), source))
    return 1 if missing else 0


def check_python(doc):
    shown = blocks(doc, "python")
    if not shown:
        print("FAILED: %s has no ```python block" % doc)
        return 1
    failed = 0
    here = os.getcwd()
    for i, code in enumerate(shown, 1):
        first = code.strip().splitlines()[0]
        with tempfile.TemporaryDirectory() as scratch:
            os.chdir(scratch)
            try:
                exec(compile(code, "%s block %d" % (doc, i), "exec"), {"__name__": "__doc__"})
                print("ok: block %d (%s)" % (i, first))
            except BaseException:  # SystemExit too: a block must not exit
                traceback.print_exc()
                print("FAILED: block %d (%s)" % (i, first))
                failed += 1
            finally:
                os.chdir(here)
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--cpp", nargs=2, metavar=("DOC", "SOURCE"))
    group.add_argument("--python", metavar="DOC")
    args = parser.parse_args()
    return check_cpp(*args.cpp) if args.cpp else check_python(args.python)


if __name__ == "__main__":
    sys.exit(main())
