"""Flights release the GIL: two threads fly at once, each as it would alone."""

import threading

import simspace


def test_two_threads_fly_at_once_and_each_equals_its_flight_alone(slv3):
    alone = simspace.Mission.load(slv3).run(dof=3).summary["final_orbit"]
    missions = [simspace.Mission.load(slv3) for _ in range(2)]
    results = [None, None]

    def fly(i):
        results[i] = missions[i].run(dof=3)

    threads = [threading.Thread(target=fly, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert r.summary["final_orbit"] == alone


def test_one_mission_flies_in_two_threads_at_once_while_a_third_sets_a_key(slv3):
    m = simspace.Mission.load(slv3)
    alone = m.run(dof=3).summary["final_orbit"]
    results = []

    def fly():
        results.append(m.run(dof=3).summary["final_orbit"])

    threads = [threading.Thread(target=fly) for _ in range(2)]
    for t in threads:
        t.start()
    m.set("launch.azimuth", m.get("launch.azimuth"))  # waits for the flights, changes nothing
    for t in threads:
        t.join()
    assert results == [alone, alone]
    assert m.run(dof=3).summary["final_orbit"] == alone


def test_python_runs_while_a_flight_is_in_the_air(slv3):
    # With the GIL held for the whole flight this thread could not count at all until the
    # flight returned; released, it counts through the flight.
    mission = simspace.Mission.load(slv3)
    started = threading.Event()
    done = threading.Event()

    def fly():
        started.set()
        mission.run(dof=6)
        done.set()

    t = threading.Thread(target=fly)
    t.start()
    started.wait()
    count = 0
    while not done.is_set():
        count += 1
    t.join()
    k_min_count = 10000  # a flight of tenths of a second at millions of loops a second
    assert count > k_min_count
