# Type stubs of the compiled module (python/src/module.cpp). Units: SI; frames: ENU world,
# body frame of the sensor; quaternions q_b_to_w, Hamilton, w x y z.
from typing import Any, Callable, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

STEP_DTYPE: np.dtype[np.void]
"""One step: index, t_start_s, t_end_s (s), first_sample, samples, p_start_w, p_end_w (m, ENU,
3 each), velocity_error_w (m/s, 3), vz_max_mps, vz_min_mps (m/s), height_class (+1 up, -1 down,
0 level), heading_rad (rad)."""

METHODS: list[str]
"""The method names, the default first: the list of methods()."""

DEFAULT_METHOD: str
"""The default of every call: the most accurate causal method."""

def methods() -> list[str]:
    """The tracking methods, the default first (as `footnav track --list-methods`)."""

def method_descriptions() -> dict[str, str]:
    """{name: one-line description} of every method, in the order of methods()."""

FORMATS: list[str]
"""Recording formats footnav.read knows (besides "auto")."""

class TrackResult:
    """A tracked recording, one row per input sample."""

    method: str
    poses: npt.NDArray[np.void]
    """(N,) records (t_s, p_w, v_w, q_b_to_w, stance, step) that the arrays below view, no copy."""
    t: FloatArray
    """(N,) s."""
    position: FloatArray
    """(N, 3) m, ENU, origin at the first sample (p_w)."""
    velocity: FloatArray
    """(N, 3) m/s, ENU (v_w)."""
    quaternion: FloatArray
    """(N, 4) q_b_to_w, Hamilton, w x y z."""
    stance: npt.NDArray[np.bool_]
    """(N,) True in a zero-velocity phase."""
    step: npt.NDArray[np.uint32]
    """(N,) steps ended at or before each sample."""
    steps: npt.NDArray[np.void]
    """(K,) records of STEP_DTYPE."""
    summary: dict[str, Any]
    """samples, duration_s, steps, distance_2d_m, final_position_m, return_error_2d_m,
    return_error_3d_m, faults {...}, c1_segments, c2_segments."""
    strides: Optional[dict[str, Any]]
    """StrideColumns with "bouts" and "walk", as footnav.gait returns them, where the gait was
    analysed (each foot of a PairResult); None from track and Tracker.result."""
    def __len__(self) -> int: ...

class Recording:
    """A recording in SI units and the sensor's body frame."""

    path: str
    format: str
    nominal_rate_hz: float
    """Hz."""
    gyro_range_rad_s: float
    """rad/s, the gyro's full scale where the file states it (raw-counts-csv), else 0."""
    t: FloatArray
    """(N,) s, the file's own clock."""
    accel: FloatArray
    """(N, 3) m/s^2, specific force, body frame (+g up at rest)."""
    gyro: FloatArray
    """(N, 3) rad/s, body frame."""
    mag: Optional[FloatArray]
    """(N, 3) uT, body frame, NaN where a reading is missing; None without a magnetometer."""
    stats: dict[str, Any]
    """repeated_timestamps, gaps, max_dt_s, nan_fields, saturated_samples, dropped_lines, warnings."""
    def __len__(self) -> int: ...

def track(
    t: ArrayLike,
    accel: ArrayLike,
    gyro: ArrayLike,
    mag: Optional[ArrayLike] = None,
    method: str = "eskf",
    *,
    check_finite: bool = True,
    geojson: Optional[str] = None,
    gpx: Optional[str] = None,
    origin: Optional[Union[str, Tuple[float, ...]]] = None,
    start_utc_s: float = 0.0,
    map_name: str = "footnav track",
    **settings: Any,
) -> TrackResult:
    """Tracks a whole recording: t (N,) s, accel (N, 3) m/s^2, gyro (N, 3) rad/s, mag (N, 3) uT
    or None, all in the body frame. settings: C++ settings field names, nested ones joined by
    "_" (see default_settings). Raises ValueError on wrong shapes, NaN (when check_finite) and
    unknown settings."""

StrideColumns = dict[str, npt.NDArray[Any]]
"""{column: (K,) array}, one key per column of `footnav gait --csv`, in its order: stride, bout
(int64, 1-based), t_ms_s, t_tc_s, t_ic_s (s: mid-stance before, toe off, heel strike),
ms_sample, tc_sample, ic_sample (int64, 0-based), stride_time_s, stance_time_s, swing_time_s
(s), stance_share, swing_share (0..1), cadence_steps_per_min (1/min), stride_length_m,
gait_speed_mps (m/s), height_change_m, max_lift_m, lateral_excursion_m (m), turning_angle_rad,
pitch_ic_rad, pitch_tc_rad (rad); float64, NaN where a stride has no value."""

def _gait(
    t: ArrayLike,
    accel: ArrayLike,
    gyro: ArrayLike,
    mag: Optional[ArrayLike] = None,
    method: str = "eskf",
    *,
    check_finite: bool = True,
    **settings: Any,
) -> dict[str, Any]:
    """footnav.gait on arrays: StrideColumns, with "bouts" (a list of {"bout", "strides",
    "t_start_s", "t_end_s", "parameters": {name: {"n", "mean", "sd", "cv"}}}) and "walk" (the
    same over the whole walk, bout 0, or None without strides)."""

PairStepColumns = dict[str, npt.NDArray[Any]]
"""{column: (K,) array}, every step of either foot in time order, the columns of `footnav track
--left --right --steps`: foot (str, "left" or "right"), stride (int64, that foot's stride
number), t_ic_s (s, its initial contact, the left's clock), straight (bool), step_length_m,
stride_width_m (m, > 0 with each foot on its side, < 0 crossed), double_support_s (s); float64,
NaN where a step has no value."""

class PairResult:
    """Two feet of one walker tracked together, in one world (the left's) and on the left's
    clock."""

    method: str
    fused: bool
    """False: each foot tracked alone, only the right put into the left's world."""
    left: TrackResult
    """The left foot, with its strides."""
    right: TrackResult
    """The right foot in the pair's world, its times on the left's clock, with its strides."""
    body: dict[str, FloatArray]
    """t_s (N,) s and p_w (N, 3) m: mid-foot at the left's samples."""
    separation_m: FloatArray
    """(N,) m, the distance of the feet at the left's samples."""
    steps: PairStepColumns
    clock: dict[str, Union[float, int, bool]]
    """estimated (bool), offset_s (s), drift (s/s), reference_t_s (s, right clock), offset_std_s
    (s), drift_std (s/s), windows: t_left = t_right + offset_s + drift (t_right - reference_t_s)."""
    frame: dict[str, Union[float, bool]]
    """ready (bool), ready_t_s (s, NaN when not found), yaw_right_to_left_rad (rad)."""
    constraint: dict[str, Union[float, int]]
    """step_reach_m (m), updates, rejected (samples), max_before, max_after (the normalised
    separation, 1 on the reach)."""

def _track_pair(
    left_t: ArrayLike,
    left_accel: ArrayLike,
    left_gyro: ArrayLike,
    left_mag: Optional[ArrayLike],
    right_t: ArrayLike,
    right_accel: ArrayLike,
    right_gyro: ArrayLike,
    right_mag: Optional[ArrayLike],
    method: str = "eskf",
    *,
    check_finite: bool = True,
    fuse: bool = True,
    leg_length_m: Optional[float] = None,
    reach_m: Optional[float] = None,
    initial_separation_m: float = 0.2,
    estimate_clock: bool = False,
    left_gyro_range_rad_s: float = 0.0,
    right_gyro_range_rad_s: float = 0.0,
    **settings: Any,
) -> PairResult:
    """footnav.track_pair on arrays; the right's clock from the gait when estimate_clock; each
    foot's gyro range as its file states it (0: none)."""

def _same_recording(left_path: str, right_path: str) -> bool:
    """Whether the two paths are one file."""

def read(
    path: str,
    format: str = "auto",
    sensor: Optional[str] = None,
    *,
    columns: str = "",
    accel_unit: str = "m/s2",
    gyro_unit: str = "rad/s",
    mag_unit: str = "uT",
    rate_hz: float = 0.0,
    time_scale: float = 1.0,
) -> Recording:
    """Reads a recording as `footnav track` does. Raises ValueError "file:line:column: ..."."""

def evaluate(manifest_path: str, method: str = "eskf", *, jobs: int = 0) -> dict[str, Any]:
    """The document of `footnav eval --manifest PATH --json`."""

def default_settings(method: str = "eskf") -> dict[str, Union[float, bool, str, None]]:
    """Every setting keyword of `method` with its default."""

def _read_manifest(path: str) -> list[dict[str, Any]]:
    """A manifest's recordings as `footnav eval` reads them: id, path (resolved), format, sensor
    (or None), truth (the kinds)."""

class Tracker:
    """Streaming tracker: push samples as they arrive; steps are returned as they end."""

    def __init__(
        self,
        method: str = "eskf",
        *,
        check_finite: bool = True,
        keep_history: bool = True,
        on_step: Optional[Callable[[np.void], Any]] = None,
        gait: bool = True,
        on_stride: Optional[Callable[[dict[str, Union[int, float]]], Any]] = None,
        **settings: Any,
    ) -> None: ...
    def push(
        self,
        t: Union[float, ArrayLike],
        accel: ArrayLike,
        gyro: ArrayLike,
        mag: Optional[ArrayLike] = None,
    ) -> npt.NDArray[np.void]:
        """One sample (t scalar, (3,) vectors) or a block ((N,), (N, 3)); returns the steps
        (STEP_DTYPE) that ended within them (on_stride gets the strides that became final)."""
    def finish(self) -> npt.NDArray[np.void]:
        """The end of the input: the last step (STEP_DTYPE) if it waited for its stance to end;
        the last poses go to the gait analysis as they are."""
    def pop_strides(self) -> StrideColumns:
        """The strides that became final since the last call (needs gait=True)."""
    def gait(self) -> dict[str, Any]:
        """Every stride so far with "bouts" and "walk", as footnav.gait returns them (needs
        gait=True and keep_history=True)."""
    def result(self) -> TrackResult:
        """Everything pushed so far, final poses (needs keep_history=True)."""
    def pose(self) -> dict[str, Any]:
        """The last pose: t_s, position, velocity, quaternion, stance, step, final."""
    def reset(self) -> None: ...
    @property
    def method(self) -> str: ...
    @property
    def samples(self) -> int: ...
    @property
    def steps(self) -> int: ...
    @property
    def strides(self) -> int:
        """Strides final so far."""
