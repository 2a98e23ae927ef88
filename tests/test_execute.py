"""The pre-executor of `make book` (book/_execute/parallel.py): its sliced wait for a kernel."""

import asyncio
import importlib.util
from pathlib import Path
from queue import Empty

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def parallel():
    spec = importlib.util.spec_from_file_location(
        "book_parallel", ROOT / "book" / "_execute" / "parallel.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class _Socket:
    """A socket whose poll finds a message only on poll number ``ready_on`` (never if None)."""

    def __init__(self, ready_on):
        self.ready_on, self.polls = ready_on, []

    async def poll(self, timeout_ms):
        self.polls.append(timeout_ms)
        await asyncio.sleep(timeout_ms / 1000 if len(self.polls) != self.ready_on else 0)
        return len(self.polls) == self.ready_on


class _Channel:
    def __init__(self, socket):
        self.socket = socket

    async def _recv(self):
        return {"msg_type": "execute_reply"}


def _get(parallel, socket, timeout):
    return asyncio.run(parallel._get_msg_in_slices(_Channel(socket), timeout))


def test_a_message_found_by_a_later_poll_is_returned(parallel, monkeypatch):
    """A message that a first poll misses is returned by the next slice, not after the timeout."""
    monkeypatch.setattr(parallel, "POLL_SLICE", 0.01)
    socket = _Socket(ready_on=3)
    assert _get(parallel, socket, timeout=100.0) == {"msg_type": "execute_reply"}
    assert socket.polls == [10, 10, 10]


def test_no_poll_is_longer_than_a_slice_and_the_timeout_still_holds(parallel, monkeypatch):
    """Each poll waits at most POLL_SLICE; with no message, Empty comes once the timeout is up."""
    monkeypatch.setattr(parallel, "POLL_SLICE", 0.02)
    socket = _Socket(ready_on=None)
    with pytest.raises(Empty):
        _get(parallel, socket, timeout=0.05)
    assert len(socket.polls) >= 2  # 50 ms in slices of 20 (fewer when a sleep overruns)
    assert max(socket.polls) == 20 and min(socket.polls) >= 1  # never a 0 ms spin


def test_without_a_timeout_it_waits_in_slices_until_a_message(parallel, monkeypatch):
    """timeout=None (the output channel's wait) polls slice after slice until a message comes."""
    monkeypatch.setattr(parallel, "POLL_SLICE", 0.005)
    socket = _Socket(ready_on=5)
    assert _get(parallel, socket, timeout=None)["msg_type"] == "execute_reply"
    assert socket.polls == [5] * 5


def test_the_workers_use_the_sliced_wait(parallel, monkeypatch):
    """_worker_setup installs the sliced wait on jupyter_client's async channel."""
    from jupyter_client.channels import AsyncZMQSocketChannel
    from nbclient import NotebookClient

    for cls, name in [(AsyncZMQSocketChannel, "get_msg"),
                      (NotebookClient, "async_start_new_kernel"),
                      (NotebookClient, "async_start_new_kernel_client")]:  # fmt: skip
        monkeypatch.setattr(cls, name, getattr(cls, name))  # restored after the test
    parallel._worker_setup(str(ROOT / "_build" / ".test-kernel-start"))
    assert AsyncZMQSocketChannel.get_msg is parallel._get_msg_in_slices
