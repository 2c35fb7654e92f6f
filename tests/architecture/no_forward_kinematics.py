"""Fails when a controller's compiled code can reach forward kinematics.

Usage: no_forward_kinematics.py NM CONTROLLER_SOURCE OBJECT...

Starting from the object file compiled from CONTROLLER_SOURCE, follows every
undefined symbol to the object (among those given) that defines it, and so
on; reports a path to any forward-kinematics symbol. A controller that runs on
leg sensors alone (the hybrid SMC, thesis 5.3) must never get there, however
it is refactored: a call through a helper in another file is found as well.
Calls through function pointers or virtual functions are not followed; the
controller's own test (garbage pose, bit-identical forces) covers reading the
loop's estimate.
"""
import subprocess
import sys

FORBIDDEN = ("solve_forward_kinematics", "LegSensor")


def symbols(nm, obj):
    out = subprocess.run([nm, "-C", obj], check=True, capture_output=True, text=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split(None, 2) if not line.startswith(" ") else ["", *line.split(None, 1)]
        if len(parts) < 3:
            continue
        kind, name = parts[1], parts[2]
        if kind == "U":
            undefined.add(name)
        elif kind in "TtWw":
            defined.add(name)
    return defined, undefined


def main():
    nm, source, objects = sys.argv[1], sys.argv[2], sys.argv[3:]
    start = [o for o in objects if o.endswith("/" + source + ".o")]
    if len(start) != 1:
        sys.exit(f"no single object for {source} among {len(objects)} objects")
    table = {o: symbols(nm, o) for o in objects}
    definer = {name: o for o, (defined, _) in table.items() for name in defined}
    seen, queue = {start[0]: []}, [start[0]]
    while queue:
        obj = queue.pop()
        for name in sorted(table[obj][1]):
            path = seen[obj] + [name]
            if any(f in name for f in FORBIDDEN):
                sys.exit(f"{source} reaches forward kinematics:\n  " + "\n  -> ".join(path))
            nxt = definer.get(name)
            if nxt and nxt not in seen:
                seen[nxt] = path
                queue.append(nxt)
    print(f"{source}: no forward kinematics reachable ({len(seen)} objects followed)")


if __name__ == "__main__":
    main()
