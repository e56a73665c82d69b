#!/usr/bin/env python3
"""Makes data/ (the robot descriptions and the tracking reference of the built-in problems)
from the public reference files.

    scripts/make_data.py REFERENCE_DIR [--out data]

REFERENCE_DIR holds satellite/satellite.urdf, satellite/com_tracking_reference.csv and
valkyrie/valkyrie_sim.urdf + .srdf (origins and licences: data/README.md). Only the facts the
problems use are kept: link and joint names, joint types, frames (origins), axes, limits,
masses and inertias; the SRDF keeps its groups and virtual joints. Visual and collision
geometry, meshes, Gazebo plugins, sensors, transmissions and the SRDF's collision matrix are
dropped. The output is deterministic (same input, same bytes), so a rerun shows no diff.
"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET

URDF_LINK_KEEP = {"inertial"}
URDF_JOINT_KEEP = {"origin", "parent", "child", "axis", "limit"}
SRDF_KEEP = {"group", "virtual_joint"}


def banner(source, licence):
    return (f" Made by scripts/make_data.py from {source} (kinematics and inertia only).\n"
            f"     {licence} See data/README.md. ")


def strip_urdf(path, source, licence):
    root = ET.parse(path).getroot()
    out = ET.Element("robot", {"name": root.get("name", "robot")})
    for element in root:
        if element.tag == "link":
            link = ET.SubElement(out, "link", {"name": element.get("name")})
            for child in element:
                if child.tag in URDF_LINK_KEEP:
                    link.append(child)
        elif element.tag == "joint":
            joint = ET.SubElement(out, "joint", dict(element.attrib))
            for child in element:
                if child.tag in URDF_JOINT_KEEP:
                    joint.append(child)
    return document(out, banner(source, licence))


def strip_srdf(path, source, licence):
    root = ET.parse(path).getroot()
    out = ET.Element("robot", {"name": root.get("name", "robot")})
    for element in root:
        if element.tag in SRDF_KEEP:
            out.append(element)
    return document(out, banner(source, licence))


def document(root, comment):
    for element in root.iter():
        element.tail = None
        if element.text is not None and not element.text.strip():
            element.text = None
    ET.indent(root, space="  ")
    return ('<?xml version="1.0"?>\n<!--' + comment + '-->\n' +
            ET.tostring(root, encoding="unicode") + "\n")


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
    print(f"wrote {path} ({len(text)} bytes)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reference", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path,
                        default=pathlib.Path(__file__).resolve().parent.parent / "data")
    args = parser.parse_args()
    ref = args.reference
    needed = [ref / "satellite/satellite.urdf", ref / "satellite/com_tracking_reference.csv",
              ref / "valkyrie/valkyrie_sim.urdf", ref / "valkyrie/valkyrie_sim.srdf"]
    missing = [str(p) for p in needed if not p.is_file()]
    if missing:
        sys.exit("make_data.py: missing " + ", ".join(missing))
    exotica = "BSD-3-Clause, the EXOTica project (University of Edinburgh, University of Oxford)."
    write(args.out / "satellite/satellite.urdf",
          strip_urdf(needed[0], "exotica_satellite_dynamics_solver satellite.urdf.xacro", exotica))
    write(args.out / "satellite/com_tracking_reference.csv", needed[1].read_text())
    write(args.out / "valkyrie/valkyrie.urdf",
          strip_urdf(needed[2], "exotica_examples resources/robots valkyrie_sim.urdf", exotica))
    write(args.out / "valkyrie/valkyrie.srdf",
          strip_srdf(needed[3], "exotica_examples resources/robots valkyrie_sim.srdf", exotica))


if __name__ == "__main__":
    main()
