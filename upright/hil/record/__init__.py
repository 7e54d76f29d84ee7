"""run.mcap: one file a run, for Foxglove, PlotJuggler and any MCAP reader.

Every message is on the simulator's clock (log and publish time are the
tick's simulated time in nanoseconds). The trace is a ROS 1 message (schema
encoding ros1msg: its fields little-endian, in order), binary so that numpy
packs a flush's rows at once and every value is kept exactly; every other
channel is JSON with a JSON Schema. The file is written by mcapfile.py, from
the format's specification, and read back by Foxglove's own reader.

  /upright/trace        one message a tick: every column of trace.csv by name
                        (t_s, theta_rad, theta_dot_radps, tau_nm, ...), typed
                        (float64; flags uint32, state int32, contacts bool);
                        served live as JSON (live.py)
  /upright/events       state changes, the run's outcome, each fault injected
                        with the response it expected and what was seen
  /upright/log          foxglove.Log: the DUT's log lines and the harness's
                        messages, with a level
  /upright/frames/mavlink, /upright/frames/can
                        every frame on the link, from the run's bus log,
                        decoded by the dialect or the DBC (name and fields);
                        a frame that does not decode is kept, marked rejected
  /tf                   foxglove.FrameTransforms: world -> plate -> foot -> body,
                        at SCENE_HZ
  /upright/scene        foxglove.SceneUpdate: the plate, the foot, the body,
                        the ankle, and the toe and heel forces as arrows

The trace and the scene are written as the run goes, in chunks, and the file
is flushed with trace.csv (every 100 ms of simulated time): a run that is
killed leaves a file that a reader opens up to its last flushed chunk
(`read_back(..., allow_truncated=True)`). The frames, the events and the
log are added when the run ends, from the records the run leaves anyway
(bus.tlog or bus.asc, summary.json, dut.log), which is also how
`upright export DIR` writes run.mcap for a run recorded without it.
"""

# The package's parts: schemas.py (topics, schemas, JSON helpers), scene.py (the
# 3-D scene), mcapfile.py (the MCAP writer), writer.py (the Recorder, the
# records added at the end, export),
# frames.py (a bus log's frames, decoded), reader.py (read_back, robot_moves).

from .frames import bus_frames
from .reader import ReadBack, read_back, robot_moves
from .scene import Geometry
from .schemas import (
    CAN_TOPIC,
    EVENTS_TOPIC,
    LOG_TOPIC,
    MAV_TOPIC,
    SCENE_HZ,
    SCENE_TOPIC,
    SCHEMAS,
    TF_TOPIC,
    TRACE_TOPIC,
)
from .writer import Recorder, export, state_changes

__all__ = [
    "CAN_TOPIC",
    "EVENTS_TOPIC",
    "LOG_TOPIC",
    "MAV_TOPIC",
    "SCENE_HZ",
    "SCENE_TOPIC",
    "SCHEMAS",
    "TF_TOPIC",
    "TRACE_TOPIC",
    "Geometry",
    "ReadBack",
    "Recorder",
    "bus_frames",
    "export",
    "read_back",
    "robot_moves",
    "state_changes",
]
