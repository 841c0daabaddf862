"""Loopback ports for listeners are picked below the kernel's ephemeral range: a port from
bind(0) is an ephemeral one, which a session connecting meanwhile was once given, and the
listener opened on it next failed with 'address already in use' (a full test run)."""

from __future__ import annotations

import socket

from baton.ports import _ephemeral_low, free_loopback_port


def test_ports_are_free_distinct_and_below_the_ephemeral_range() -> None:
    low = _ephemeral_low()
    ports = [free_loopback_port() for _ in range(50)]
    assert len(set(ports)) == 50
    assert all(1024 <= p < low for p in ports), (low, ports)
    with socket.socket() as s:
        s.bind(("127.0.0.1", ports[-1]))  # free indeed


def test_a_port_in_use_is_passed_over(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import itertools

    from baton import ports

    taken = free_loopback_port()
    low = max(ports.LOWEST, _ephemeral_low() - ports.SPAN)
    with socket.socket() as holder:
        holder.bind(("127.0.0.1", taken))
        holder.listen()
        monkeypatch.setattr(ports, "_order", itertools.count(taken - low))  # the walk at it
        assert free_loopback_port() > taken  # the next free one after it
