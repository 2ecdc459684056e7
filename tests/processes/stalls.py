"""The machine's own stalls in the same run, from the priority-99 cyclictest that lib.sh's
start_stall_probe runs on every CPU: a wake-up later than the probe's histogram limit means the
hypervisor (or the kernel) did not run that CPU for so long; no process of ours can cause it
(the probe outranks them) or avoid it. Used to tell such a stall from a fault of the loop."""
import re


def machine_stalls(path):
    """{'limit_us', 'episodes': per CPU, 'max_us': per CPU} from cyclictest's --histfile."""
    text = open(path).read()
    def field(name):
        m = re.search(rf"^# {name}:((?: \d+)+)\s*$", text, re.M)
        if not m:
            raise SystemExit(f"{path}: no '# {name}' line: did the stall probe run?")
        return [int(x) for x in m.group(1).split()]
    rows = [line for line in text.splitlines() if line and not line.startswith("#")]
    return {"limit_us": len(rows), "episodes": field("Histogram Overflows"),
            "max_us": field("Max Latencies")}


def stalls_on(stalls, cpu):
    """Episodes over the limit on one CPU (the last one if the machine has fewer)."""
    return stalls["episodes"][min(cpu, len(stalls["episodes"]) - 1)]


def describe(stalls):
    per_cpu = ", ".join(f"cpu{i} {n} (max {m / 1e3:.1f} ms)"
                        for i, (n, m) in enumerate(zip(stalls["episodes"], stalls["max_us"])))
    return f"machine stalls > {stalls['limit_us'] / 1e3:.0f} ms (priority-99 probe): {per_cpu}"
