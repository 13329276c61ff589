"""The streaming Tracker gives what the batch call gives, however the samples are chunked."""

import numpy as np
import pytest

import footnav
from conftest import recording


@pytest.fixture(scope="module")
def walk(data_dir):
    return footnav.read(recording(data_dir, "xio-gait-tracking/short_walk.csv"))


@pytest.fixture(scope="module")
def walk_mag(data_dir):
    return footnav.read(recording(data_dir, "openshoe/Measurement_100521_44.txt"))


def stream(rec, method, chunks, **settings):
    seen = []
    tr = footnav.Tracker(method, on_step=seen.append, **settings)
    returned = []
    start = 0
    for n in chunks:
        end = min(start + n, len(rec))
        if end <= start:
            break
        sl = slice(start, end)
        mag = None if rec.mag is None else rec.mag[sl]
        if end - start == 1:  # one sample: scalar t and (3,) vectors
            mag1 = None if mag is None else mag[0]
            returned.append(tr.push(float(rec.t[start]), rec.accel[start], rec.gyro[start], mag1))
        else:
            returned.append(tr.push(rec.t[sl], rec.accel[sl], rec.gyro[sl], mag))
        start = end
    assert start == len(rec)
    returned.append(tr.finish())  # the end of the input: the last step, if it waited for its stance
    return tr, np.concatenate(returned), seen


def random_chunks(n, seed):
    rng = np.random.default_rng(seed)
    sizes = rng.integers(1, 400, size=n)  # many single samples and blocks
    sizes[::3] = 1
    return sizes


@pytest.mark.parametrize("method", [m for m in footnav.methods() if m != "eskf-smooth"])
def test_stream_equals_batch(walk, method):
    batch = footnav.track(walk.t, walk.accel, walk.gyro, walk.mag, method=method)
    tr, returned, seen = stream(walk, method, random_chunks(len(walk), 7))
    res = tr.result()
    assert tr.samples == len(walk)
    assert np.array_equal(res.position, batch.position)
    assert np.array_equal(res.velocity, batch.velocity)
    assert np.array_equal(res.quaternion, batch.quaternion)
    assert np.array_equal(res.stance, batch.stance)
    assert len(returned) == len(seen) == len(batch.steps) == tr.steps > 5
    assert np.array_equal(returned["t_end_s"], batch.steps["t_end_s"])
    assert [s["index"] for s in seen] == list(range(1, len(seen) + 1))
    # Every method's steps are final when emitted: the very records of the batch call.
    assert np.array_equal(returned, batch.steps)
    assert res.summary == batch.summary


def test_stream_with_magnetometer(walk_mag):
    batch = footnav.track(walk_mag.t, walk_mag.accel, walk_mag.gyro, walk_mag.mag, method="paper")
    tr, returned, _ = stream(walk_mag, "paper", [1000] * (len(walk_mag) // 1000 + 1))
    assert np.array_equal(tr.result().position, batch.position)
    assert np.array_equal(returned, batch.steps)
    assert batch.summary["faults"]["nonfinite_mag"] > 0


def test_provisional_then_final(walk):
    tr = footnav.Tracker("paper", keep_history=False)
    finals = []
    for i in range(0, len(walk), 50):
        tr.push(walk.t[i:i + 50], walk.accel[i:i + 50], walk.gyro[i:i + 50])
        finals.append(tr.pose()["final"])
    assert True in finals and False in finals  # swings are provisional, stances final
    with pytest.raises(ValueError, match="keep_history"):
        tr.result()
    tr.reset()
    assert tr.samples == 0 and tr.steps == 0


def test_stream_refuses_offline_methods():
    with pytest.raises(ValueError, match="smooth"):
        footnav.Tracker("eskf-smooth")
    with pytest.raises(ValueError, match="smooth"):
        footnav.Tracker("eskf", smooth=True)
