#!/usr/bin/python3
"""Derives configs/robots/alpha-quadruped.yaml from configs/robots/alpha.yaml:
ALPHA without its middle legs (L2, R2), its other four legs as they are,
trotting in diagonal pairs. Line by line, so the result stays comparable
with ALPHA's file (every kept line is ALPHA's, its sources beside it).

Run from the repository root: scripts/derive_quadruped.py [OUT] (rewrites
the file, or writes OUT; CTest's Scripts.QuadrupedFileIsDerivedFromAlpha
compares the two).
The choices are argued in ARCHITECTURE.md, "The quadruped".
"""
import re
import sys

SOURCE = "configs/robots/alpha.yaml"
TARGET = "configs/robots/alpha-quadruped.yaml"
REMOVED_LEGS = ("L2", "R2")
# Diagonal pairs (a trot): R1 with L3 first, L1 with R3 tau steps later, as
# ALPHA's first tripod starts with R1 and R3's group follows its own.
PHASE_GROUPS = {"L1": 1, "L3": 0, "R1": 0, "R3": 1}

HEADER = """# ALPHA-Q: a quadruped of four of ALPHA's legs, derived from
# configs/robots/alpha.yaml by scripts/derive_quadruped.py (re-derive, do not
# edit): ALPHA without its middle legs (L2, R2: their coxa, femur, tibia and
# foot links and their six servos), every other body, joint, servo and
# setting ALPHA's. Ours, not a robot of the paper: the authors run a
# quadruped rolling a cylinder (their repository's README) in a scene that
# is not public, so this one keeps ALPHA's own legs and body (the makers'
# 1:1 model), which the same LCPG modules and ROC drive. The legs trot in
# diagonal pairs (phase groups R1+L3, then L1+R3 tau steps later). Its mass:
# the paper's 4.7 kg less the two middle legs' links [usd] (the battery,
# electronics and IMU stay: missing_mass). ARCHITECTURE.md, "The quadruped".
#
"""


def body_blocks(lines, start):
    """(name, first, end) of each body under `bodies:` from line `start`."""
    blocks = []
    k = start
    while k < len(lines):
        m = re.match(r"^    ([A-Za-z0-9_]+):\s*$", lines[k])
        if not m:
            k += 1
            continue
        end = k + 1
        while end < len(lines) and not re.match(r"^    [A-Za-z0-9_]+:\s*$", lines[end]) and lines[end].startswith("      "):
            end += 1
        blocks.append((m.group(1), k, end))
        k = end
    return blocks


def field(lines, first, end, key):
    for line in lines[first:end]:
        m = re.match(rf"^      {key}: ([^#]*?)\s*(#.*)?$", line)
        if m:
            return m.group(1).strip().strip('"')
    return None


def main():
    target = sys.argv[1] if len(sys.argv) > 1 else TARGET
    with open(SOURCE) as f:
        lines = f.read().split("\n")
    bodies_at = next(k for k, line in enumerate(lines) if line.startswith("  bodies:"))
    blocks = body_blocks(lines, bodies_at + 1)
    parent = {name: field(lines, a, b, "parent") for name, a, b in blocks}
    joint = {name: field(lines, a, b, "joint") for name, a, b in blocks}
    mass = {name: float(field(lines, a, b, "mass_kg")) for name, a, b in blocks}

    def on_removed_leg(name):
        while name:
            j = joint.get(name) or ""
            if any(j.startswith(leg + "_") for leg in REMOVED_LEGS):
                return True
            name = parent.get(name)
        return False

    removed_bodies = {name for name, _, _ in blocks if on_removed_leg(name)}
    removed_mass = sum(mass[name] for name in removed_bodies)
    drop = set()
    for name, a, b in blocks:
        if name in removed_bodies:
            drop.update(range(a, b))
    out = []
    in_joints = False
    skip_joint_leg = False
    for k, line in enumerate(lines):
        if k in drop:
            continue
        if line.startswith("  joints:"):
            in_joints = True
        elif re.match(r"^  [a-z_]+:", line):
            in_joints = False
        m = re.match(r"^    ([A-Z][A-Za-z0-9]*):(.*)$", line)
        if m and m.group(1) in REMOVED_LEGS:
            skip_joint_leg = in_joints  # a joints.<leg>: block; a legs.<leg>: line goes alone
            continue
        if skip_joint_leg:
            if line.startswith("      "):
                continue
            skip_joint_leg = False
        m = re.match(r"^(    (L1|L3|R1|R3): \{.*phase_group: )(\d)(.*)$", line)
        if m:
            line = m.group(1) + str(PHASE_GROUPS[m.group(2)]) + m.group(4)
        line = re.sub(r"^  name: ALPHA$", "  name: ALPHA-Q", line)
        line = line.replace("# rolling); phase group: the tripods [paper], R1 L2 R3 start first and",
                            "# rolling); phase group: diagonal pairs (ours), R1 L3 start first and")
        line = line.replace("# L1 R2 L3 tau steps later [code]; foot: the body of the foot sphere [usd].",
                            "# L1 R3 tau steps later; foot: the body of the foot sphere [usd].")
        line = line.replace("a 21-servo reply train", "a 15-servo reply train")
        line = line.replace("# IDs 10 k + j: k = 1 left hind,", "# IDs 10 k + j (ALPHA's; k = 3, 4 are gone): k = 1 left hind,")
        m = re.match(r"^  total_mass_kg: ([0-9.]+)(.*)$", line)
        if m:
            total = float(m.group(1)) - removed_mass
            line = f"  total_mass_kg: {total:.4f}   # ALPHA's 4.7 kg [paper] less its middle legs' links, {removed_mass:.4f} kg [usd]"
        out.append(line)
    for leg in REMOVED_LEGS:
        if any(re.match(rf"^\s+joint: {leg}_", line) for line in out):
            sys.exit(f"{leg}'s joints are still in the output")
    with open(target, "w") as f:
        f.write(HEADER + "\n".join(out))
    print(f"{target}: removed {len(removed_bodies)} bodies ({removed_mass:.4f} kg)")


if __name__ == "__main__":
    main()
