#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Projects a calligraphy-mpi run's wall time on more cores from the per-task times of a run
(DIR/tasks.json, best measured with one thread per rank):

    /usr/bin/python3 tools/project_cluster_time.py DIR/tasks.json --cores 8 32 128

It replays rank 0's scheduling — each free rank takes the first task whose evaluator and
classifier are done, longest expected first — with the measured seconds, one rank per core,
and adds the part of the job that stays on rank 0 (verification, galleries, renders, the
report: `tail_seconds`, measured as the run's wall time minus its task phase, if given). The
projection assumes the tasks take on every core what they took here; it ignores the transfer
of files to rank 0 (kilobytes to a few megabytes a task). Not a test.
"""
import argparse
import heapq
import json


def needs(task, other):
    """A class's learning waits for its evaluator and for the classifier."""
    if task["kind"] != "learning":
        return False
    stroke = task["task"].split(" ", 1)[1]
    return other["kind"] == "classifier" or other["task"] == "evaluator " + stroke


def priority(task, tasks):
    waiting = max([o["expected_seconds"] for o in tasks if needs(o, task)], default=0.0)
    return task["expected_seconds"] + waiting


def makespan(tasks, cores):
    pending = sorted(tasks, key=lambda t: -priority(t, tasks))
    done, running, clock = set(), [], 0.0
    free = cores
    while pending or running:
        started = True
        while free > 0 and started:
            started = False
            for task in pending:
                if not any(needs(task, o) for o in pending if o is not task) and \
                        not any(needs(task, o) for _, _, o in running):
                    pending.remove(task)
                    heapq.heappush(running, (clock + task["seconds"], id(task), task))
                    free -= 1
                    started = True
                    break
        clock, _, task = heapq.heappop(running)
        done.add(task["task"])
        free += 1
    return clock


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("tasks_json")
    parser.add_argument("--cores", type=int, nargs="+", default=[2, 8, 32, 128])
    parser.add_argument("--tail-seconds", type=float, default=0.0,
                        help="the job's part after the tasks, on rank 0 (seconds)")
    arguments = parser.parse_args()
    log = json.load(open(arguments.tasks_json))
    tasks = log["tasks"]
    total = sum(t["seconds"] for t in tasks)
    longest = max(tasks, key=lambda t: t["seconds"])
    print(f"{len(tasks)} tasks, {total / 60:.1f} min of work in all; the longest "
          f"{longest['task']} {longest['seconds'] / 60:.1f} min; measured on {log['ranks']} "
          f"ranks in {log['task_phase_seconds'] / 60:.1f} min")
    for cores in arguments.cores:
        span = makespan(tasks, cores)
        print(f"{cores:4d} cores: tasks {span / 60:6.1f} min, with the rest of the job "
              f"{(span + arguments.tail_seconds) / 60:6.1f} min")


if __name__ == "__main__":
    main()
