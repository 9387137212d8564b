//! The DDS side: one ROS 2 node with the controller's topics and its parameter
//! service, read without blocking and written from the run loop's thread.

use std::time::Instant;

use nalgebra::{Quaternion as NQuaternion, UnitQuaternion, Vector3};
use ros2_client::rcl_interfaces::{SetParametersRequest, SetParametersResponse};
use ros2_client::{
    Client, Context, ContextOptions, Name, Node, NodeName, NodeOptions, Parameter, ParameterValue,
    Publisher, QosProfile, ServiceMapping, ServiceTypeName, Subscription,
    qos::{Durability, History},
};

use crate::error::Ros2Error;
use crate::mapping::Target;
use crate::msgs::{
    Clock, DiagnosticArray, Header, Pose, PoseStamped, Quaternion, TfMessage, Time, Typed, Vec3,
    Wrench, WrenchStamped,
};
use crate::options::{Middleware, Options, PoseSource};

/// A pose the robot reported, with when it was taken (its stamp) and heard.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Heard<T> {
    pub(crate) value: T,
    pub(crate) stamp: f64,
    pub(crate) at: Instant,
}

/// The latest of each thing the robot says.
#[derive(Clone, Debug, Default)]
pub(crate) struct Feedback {
    pub(crate) pose: Option<Heard<(Vector3<f64>, UnitQuaternion<f64>)>>,
    /// The wrench on the end effector, in the base frame.
    pub(crate) wrench: Option<Heard<(Vector3<f64>, Vector3<f64>)>>,
    pub(crate) clock: Option<f64>,
    /// Messages heard since the start: poses, wrenches.
    pub(crate) counts: (u64, u64),
}

enum PoseReader {
    Current(Subscription<PoseStamped>),
    Tf {
        sub: Subscription<TfMessage>,
        parent: String,
        child: String,
    },
}

/// The node and its endpoints.
pub(crate) struct Link {
    // The node owns the endpoints' discovery; it lives as long as they do.
    _node: Node,
    target_frame: Publisher<PoseStamped>,
    target_wrench: Publisher<WrenchStamped>,
    diagnostics: Publisher<DiagnosticArray>,
    wrench: Subscription<WrenchStamped>,
    pose: PoseReader,
    clock: Option<Subscription<Clock>>,
    params: Client<SetParametersRequest, SetParametersResponse>,
    frame: String,
}

fn name(namespace: &str, base: &str) -> Result<Name, Ros2Error> {
    Name::new(namespace, base).map_err(|e| Ros2Error::Name {
        name: format!("{namespace}/{base}"),
        why: format!("{e:?}"),
    })
}

fn dds<E: std::fmt::Debug>(what: &'static str) -> impl Fn(E) -> Ros2Error {
    move |e| Ros2Error::Dds {
        what,
        why: format!("{e:?}"),
    }
}

/// Reliable, the last message kept: what a controller's subscription matches.
fn command_qos() -> QosProfile {
    QosProfile::publisher_default()
        .history(History::KeepLast { depth: 1 })
        .durability(Durability::Volatile)
}

/// Best effort matches a sensor's publisher whatever its reliability.
fn sensor_qos() -> QosProfile {
    QosProfile::subscription_default()
        .reliability_best_effort()
        .history(History::KeepLast { depth: 10 })
        .durability(Durability::Volatile)
}

impl Link {
    /// Joins the domain as the node `/ebt` and opens the controller's endpoints.
    pub(crate) fn open(opts: &Options) -> Result<Link, Ros2Error> {
        let context = Context::with_options(ContextOptions::new().domain_id(opts.domain_id))
            .map_err(dds("join the DDS domain"))?;
        let node_name = NodeName::new("/", "ebt").map_err(|e| Ros2Error::Name {
            name: "/ebt".into(),
            why: format!("{e:?}"),
        })?;
        let mut node = context
            .new_node(node_name, NodeOptions::new())
            .map_err(dds("create the node"))?;
        let ns = opts.namespace.as_str();
        macro_rules! topic {
            ($ns:expr, $base:expr, $ty:ty, $qos:expr) => {
                node.create_topic(&name($ns, $base)?, <$ty>::type_name(), &$qos)
                    .map_err(dds("create a topic"))?
            };
        }
        let t = topic!(ns, "target_frame", PoseStamped, command_qos());
        let target_frame = node.create_publisher(&t, None).map_err(dds("publish"))?;
        let t = topic!(ns, "target_wrench", WrenchStamped, command_qos());
        let target_wrench = node.create_publisher(&t, None).map_err(dds("publish"))?;
        let t = topic!("/", "diagnostics", DiagnosticArray, command_qos());
        let diagnostics = node.create_publisher(&t, None).map_err(dds("publish"))?;
        let t = topic!(ns, "ft_sensor_wrench", WrenchStamped, sensor_qos());
        let wrench = node
            .create_subscription(&t, None)
            .map_err(dds("subscribe"))?;
        let pose = match &opts.pose {
            PoseSource::CurrentPose => {
                let t = topic!(ns, "current_pose", PoseStamped, sensor_qos());
                PoseReader::Current(
                    node.create_subscription(&t, None)
                        .map_err(dds("subscribe"))?,
                )
            }
            PoseSource::Tf { parent, child } => {
                let t = topic!("/", "tf", TfMessage, sensor_qos());
                PoseReader::Tf {
                    sub: node
                        .create_subscription(&t, None)
                        .map_err(dds("subscribe"))?,
                    parent: parent.clone(),
                    child: child.clone(),
                }
            }
        };
        let clock = if opts.use_sim_time {
            let t = topic!("/", "clock", Clock, sensor_qos());
            Some(
                node.create_subscription(&t, None)
                    .map_err(dds("subscribe"))?,
            )
        } else {
            None
        };
        let mapping = match opts.middleware {
            Middleware::FastDds => ServiceMapping::Enhanced,
            Middleware::CycloneDds => ServiceMapping::Cyclone,
        };
        let params = node
            .create_client::<SetParametersRequest, SetParametersResponse>(
                mapping,
                &name(ns, "set_parameters")?,
                &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
                command_qos(),
                command_qos(),
            )
            .map_err(dds("create the parameter client"))?;
        Ok(Link {
            _node: node,
            target_frame,
            target_wrench,
            diagnostics,
            wrench,
            pose,
            clock,
            params,
            frame: opts.frame.clone(),
        })
    }

    /// Takes every message that has arrived into `fb`.
    pub(crate) fn poll(&self, fb: &mut Feedback) {
        let now = Instant::now();
        while let Ok(Some((w, _))) = self.wrench.take() {
            let force = v3(&w.wrench.force);
            let torque = v3(&w.wrench.torque);
            // A wrench in another frame than the base's is the end effector's: turned by its attitude.
            let (force, torque) = match (
                &fb.pose,
                w.header.frame_id == self.frame || w.header.frame_id.is_empty(),
            ) {
                (Some(p), false) => (p.value.1 * force, p.value.1 * torque),
                _ => (force, torque),
            };
            fb.wrench = Some(Heard {
                value: (force, torque),
                stamp: w.header.stamp.secs(),
                at: now,
            });
            fb.counts.1 += 1;
        }
        match &self.pose {
            PoseReader::Current(sub) => {
                while let Ok(Some((p, _))) = sub.take() {
                    fb.pose = Some(heard_pose(&p.pose, p.header.stamp, now));
                    fb.counts.0 += 1;
                }
            }
            PoseReader::Tf { sub, parent, child } => {
                while let Ok(Some((m, _))) = sub.take() {
                    for t in m
                        .transforms
                        .iter()
                        .filter(|t| t.header.frame_id == *parent && t.child_frame_id == *child)
                    {
                        let pose = Pose {
                            position: t.transform.translation,
                            orientation: t.transform.rotation,
                        };
                        fb.pose = Some(heard_pose(&pose, t.header.stamp, now));
                        fb.counts.0 += 1;
                    }
                }
            }
        }
        if let Some(c) = &self.clock {
            while let Ok(Some((m, _))) = c.take() {
                fb.clock = Some(m.clock.secs());
            }
        }
    }

    /// Sends one period's target pose and wrench, stamped `stamp`.
    pub(crate) fn send(&self, target: &Target, stamp: f64) -> Result<(), Ros2Error> {
        let header = Header {
            stamp: Time::from_secs(stamp),
            frame_id: self.frame.clone(),
        };
        let q = target.attitude.quaternion();
        let pose = PoseStamped {
            header: header.clone(),
            pose: Pose {
                position: vec3(&target.position),
                orientation: Quaternion {
                    x: q.i,
                    y: q.j,
                    z: q.k,
                    w: q.w,
                },
            },
        };
        let wrench = WrenchStamped {
            header,
            wrench: Wrench {
                force: vec3(&target.force),
                torque: vec3(&target.torque),
            },
        };
        // The wrench first: a pose without its wrench is the safer half to miss.
        self.target_wrench
            .publish(wrench)
            .map_err(dds("publish target_wrench"))?;
        self.target_frame
            .publish(pose)
            .map_err(dds("publish target_frame"))?;
        Ok(())
    }

    /// Sends the tree's statuses.
    pub(crate) fn diagnose(&self, msg: DiagnosticArray) {
        // A lost diagnostic is not a reason to stop a robot.
        let _ = self.diagnostics.publish(msg);
    }

    /// Asks the controller for these stiffnesses (`stiffness.trans_x` ... `rot_z`);
    /// the answer is not waited for.
    pub(crate) fn set_stiffness(&self, k: &Vector3<f64>, kappa: &Vector3<f64>) {
        let names = ["trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"];
        let values = [k.x, k.y, k.z, kappa.x, kappa.y, kappa.z];
        let parameter = names
            .iter()
            .zip(values)
            .map(|(n, v)| {
                Parameter {
                    name: format!("stiffness.{n}"),
                    value: ParameterValue::Double(v),
                }
                .into()
            })
            .collect();
        let _ = self.params.send_request(SetParametersRequest { parameter });
    }

    /// Whether the controller has answered a parameter call since the last ask, and how.
    pub(crate) fn stiffness_answer(&self) -> Option<bool> {
        let mut last = None;
        while let Ok(Some((_, r))) = self.params.receive_response() {
            last = Some(r.results.iter().all(|x| x.successful));
        }
        last
    }
}

fn v3(v: &Vec3) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

fn vec3(v: &Vector3<f64>) -> Vec3 {
    Vec3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn heard_pose(p: &Pose, stamp: Time, at: Instant) -> Heard<(Vector3<f64>, UnitQuaternion<f64>)> {
    let o = &p.orientation;
    let q = UnitQuaternion::from_quaternion(NQuaternion::new(o.w, o.x, o.y, o.z));
    Heard {
        value: (v3(&p.position), q),
        stamp: stamp.secs(),
        at,
    }
}
