#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""The checkers must fail: the licence check on a file without its SPDX lines, the
gallery-load check on a loaded or unrecorded run (part "licence-load"), the format check on
a badly formatted C++ file (part "format", which needs clang-format-14).

    check_style_checkers.py ROOT WORK licence-load|format
"""
import json
import os
import subprocess
import sys


def run(*command):
    result = subprocess.run([sys.executable] + list(command), capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def check_format_checker(root, work, expect, failures):
    check_format = os.path.join(root, "scripts", "check_format.py")
    # Under the project's .clang-format: the work folder is below the build folder, so the
    # file is copied next to a copy of the style.
    with open(os.path.join(root, ".clang-format")) as f:
        style = f.read()
    with open(os.path.join(work, ".clang-format"), "w") as f:
        f.write(style)
    ugly = os.path.join(work, "ugly.cxx")
    with open(ugly, "w") as f:
        f.write("int  main( ) {\n  if(true){return 0;}\n}\n")
    expect("unformatted C++ is refused", *run(check_format, "--files", ugly), 1, "ugly.cxx")
    tidy = os.path.join(work, "tidy.cxx")
    with open(tidy, "w") as f:
        f.write("int main()\n{\n  return 0;\n}\n")
    expect("formatted C++ passes", *run(check_format, "--files", tidy), 0, "0 not formatted")
    return 1 if failures else 0


def main(root, work, part):
    os.makedirs(work, exist_ok=True)
    failures = []

    def expect(what, status, output, wanted_status, wanted_text):
        ok = status == wanted_status and wanted_text in output
        print("%s: %s (status %d)" % ("ok" if ok else "FAIL", what, status))
        if not ok:
            print(output)
            failures.append(what)

    if part not in ("licence-load", "format"):
        print("FAIL: unknown part %r" % part)
        return 1
    if part == "format":
        return check_format_checker(root, work, expect, failures)
    spdx = os.path.join(root, "scripts", "check_spdx.py")
    bare = os.path.join(work, "bare.cxx")
    with open(bare, "w") as f:
        f.write("// no licence here\nint main() { return 0; }\n")
    expect("a file without SPDX lines is refused", *run(spdx, "--files", bare), 1, "bare.cxx")
    licensed = os.path.join(work, "licensed.py")
    with open(licensed, "w") as f:
        f.write("#!/usr/bin/env python3\n# SPDX-FileCopyrightText: Copyright (c) 2026 x\n"
                "# SPDX-License-Identifier: BSD-3-Clause\n")
    expect("a file with them passes", *run(spdx, "--files", licensed), 0, "0 without")

    load_check = os.path.join(root, "Testing", "Docs", "check_gallery_load.py")
    cases = [("a gallery without a load is refused", {}, 1, "no 'load'"),
             ("a gallery timed at a load of 3.5 on 2 cores is refused",
              {"load": {"cores": 2, "max_1min": 3.5, "start": [1.0, 1, 1],
                        "end": [1.0, 1, 1]}}, 1, "3.50 on 2 cores"),
             ("a gallery timed at a load of 1.2 on 2 cores passes",
              {"load": {"cores": 2, "max_1min": 1.2, "start": [0.5, 1, 1],
                        "end": [1.0, 1, 1]}}, 0, "ok:")]
    for i, (what, record, status, text) in enumerate(cases):
        path = os.path.join(work, "gallery-%d.json" % i)
        with open(path, "w") as f:
            json.dump(record, f)
        expect(what, *run(load_check, path), status, text)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3]))
