"""Long calls release the GIL: another Python thread keeps running meanwhile."""

import threading
import time

import chimesh


def test_another_thread_runs_while_a_surface_is_built():
    done = threading.Event()
    took = []

    def work():
        t = time.perf_counter()
        chimesh.surface("torus", h=0.0025)
        took.append(time.perf_counter() - t)
        done.set()

    worker = threading.Thread(target=work)
    # With the GIL held, this thread would stop for the whole call (from
    # the start, or from any check of the loop): its longest pause would
    # be the call's duration.
    last, longest = time.perf_counter(), 0.0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
        time.sleep(0.001)
    longest = max(longest, time.perf_counter() - last)  # a stall that lasted to the end
    worker.join()
    assert took[0] > 0.2, "the call is too short to tell"
    assert longest < took[0] / 2, (longest, took[0])
