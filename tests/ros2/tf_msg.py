"""tf2_msgs/msg/TFMessage as DDS sees it, for the peer's /tf."""

from dataclasses import dataclass, field

from cyclonedds.idl import IdlStruct
from cyclonedds.idl import types as t

import msgs


@dataclass
class Transform(IdlStruct, typename="geometry_msgs::msg::dds_::Transform_"):
    translation: msgs.Vector3 = field(default_factory=msgs.Vector3)
    rotation: msgs.Quaternion = field(default_factory=msgs.Quaternion)


@dataclass
class TransformStamped(IdlStruct, typename="geometry_msgs::msg::dds_::TransformStamped_"):
    header: msgs.Header = field(default_factory=msgs.Header)
    child_frame_id: str = ""
    transform: Transform = field(default_factory=Transform)


@dataclass
class TFMessage(IdlStruct, typename="tf2_msgs::msg::dds_::TFMessage_"):
    transforms: t.sequence[TransformStamped] = field(default_factory=list)


def tf_message(header, base, ee, x):
    h = msgs.Header(stamp=header.stamp, frame_id=base)
    tr = Transform(translation=msgs.Vector3(*x))
    return TFMessage(transforms=[TransformStamped(header=h, child_frame_id=ee, transform=tr)])
