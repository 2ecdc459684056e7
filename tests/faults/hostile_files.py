#!/usr/bin/env python3
"""Writes the hostile files of issue 24 (the file half) into a folder, for
tests/faults/hostile_files_test.sh and for measuring by hand.

usage: hostile_files.py SOURCE_DIR OUT_DIR

Every file is small on disk: the big meshes are sparse (truncate), the deep URDF is 700 kB,
the million-link URDF 22 MB, the big scalar 200 MB of a sparse-free file only if --big-scalar.
Each attack gets a scenario OUT/NAME.yaml (a copy of scenarios/planar2_line.yaml with the one
thing changed) so that every process can be pointed at it.
"""
import os
import re
import sys


def main():
    src, out = os.path.abspath(sys.argv[1]), sys.argv[2]
    big_scalar = "--big-scalar" in sys.argv
    os.makedirs(out, exist_ok=True)
    base = open(os.path.join(src, "scenarios", "planar2_line.yaml"), encoding="utf-8").read()
    urdf = open(os.path.join(src, "models", "planar2.urdf"), encoding="utf-8").read()

    def scenario(name, text=None, urdf_name=None, extra=""):
        t = base if text is None else text
        if urdf_name is not None:
            t = t.replace("../models/planar2.urdf", urdf_name)
        with open(os.path.join(out, name + ".yaml"), "w", encoding="utf-8",
                  errors="surrogateescape") as f:
            f.write(t + extra)

    def write(name, text):
        with open(os.path.join(out, name), "w", encoding="utf-8") as f:
            f.write(text)

    # A mesh on link1 named FILE (MuJoCo reads .stl).
    def with_mesh(filename):
        visual = f'<visual><geometry><mesh filename="{filename}"/></geometry></visual>'
        return urdf.replace('<link name="link1">', '<link name="link1">' + visual, 1)

    for name, size in (("mesh4g", 4 << 30), ("mesh2g", (2 << 30) + 4096)):
        with open(os.path.join(out, name + ".stl"), "wb") as f:
            f.truncate(size)
        write(name + ".urdf", with_mesh(name + ".stl"))
        scenario(name, urdf_name=name + ".urdf")
    # Nesting 100,000 deep inside the base link (700 kB).
    depth = 100000
    write("deep.urdf", urdf.replace('<link name="base_link">',
                                    '<link name="base_link">' + "<a>" * depth + "</a>" * depth, 1))
    scenario("deep", urdf_name="deep.urdf")
    # A million links (22 MB), and 20,000 (450 kB: under the size bound, over the count bound).
    for name, count in (("links1m", 10**6), ("links20k", 20000)):
        links = "".join(f'<link name="x{i}"/>' for i in range(count))
        write(name + ".urdf", urdf.replace("</robot>", links + "</robot>"))
        scenario(name, urdf_name=name + ".urdf")
    # Not files: a FIFO and /dev/zero as the URDF, a folder.
    fifo = os.path.join(out, "fifo.urdf")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    scenario("fifo_urdf", urdf_name="fifo.urdf")
    scenario("dev_zero_urdf", urdf_name="/dev/zero")
    # Key files: a FIFO, modes 0640 and 0660, a good one (0600).
    key = os.urandom(32)
    for name, mode in (("key0640", 0o640), ("key0660", 0o660), ("key0600", 0o600)):
        path = os.path.join(out, name)
        with open(path, "wb") as f:
            f.write(key)
        os.chmod(path, mode)
    if not os.path.exists(os.path.join(out, "key_fifo")):
        os.mkfifo(os.path.join(out, "key_fifo"), 0o600)
    # Scenario quirks: duplicate keys (top level and in a section), an unsafe name, non-UTF-8.
    models = os.path.join(src, "models", "planar2.urdf")
    plain = base.replace("../models/planar2.urdf", models)
    scenario("dup_duration", plain.replace("duration: 4.0", "duration: 6\nduration: 86400"))
    scenario("dup_epsilon", plain.replace("  epsilon: 0.01", "  epsilon: 0.03\n  epsilon: 1.0"))
    scenario("name_dotdot", re.sub(r"^name: .*$", "name: '..'", plain, flags=re.M))
    scenario("name_slash", re.sub(r"^name: .*$", "name: a/b", plain, flags=re.M))
    with open(os.path.join(out, "name_latin1.yaml"), "wb") as f:
        f.write(re.sub(r"^name: .*$", "name: caf\udce9", plain,
                       flags=re.M).encode("utf-8", "surrogateescape"))
    with open(os.path.join(out, "description_latin1.yaml"), "wb") as f:
        f.write(re.sub(r"^description: .*$", "description: \"na\udcefve\"", plain,
                       flags=re.M).encode("utf-8", "surrogateescape"))
    # A scalar over the scalar bound but in a file under the file bound (100 kB).
    scenario("long_scalar", re.sub(r"^description: .*$", "description: " + "x" * 100000, plain,
                                   flags=re.M))
    if big_scalar:  # 200 MB (the attack; the file bound refuses it)
        scenario("scalar200m", re.sub(r"^description: .*$", "description: " + "x" * (200 << 20),
                                      plain, flags=re.M))


if __name__ == "__main__":
    main()
