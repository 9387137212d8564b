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
use crate::feedback::{Feedback, Heard};
use crate::mapping::Target;
use crate::msgs::{
    Clock, DiagnosticArray, Header, Pose, PoseStamped, Quaternion, TfMessage, Time, Typed, Vec3,
    Wrench, WrenchStamped,
};
use crate::options::{Middleware, Options, PoseSource};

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
        let target_frame = publisher::<PoseStamped>(&mut node, ns, "target_frame")?;
        let target_wrench = publisher::<WrenchStamped>(&mut node, ns, "target_wrench")?;
        let diagnostics = publisher::<DiagnosticArray>(&mut node, "/", "diagnostics")?;
        let wrench = subscription::<WrenchStamped>(&mut node, ns, "ft_sensor_wrench")?;
        let pose = match &opts.pose {
            PoseSource::CurrentPose => {
                PoseReader::Current(subscription(&mut node, ns, "current_pose")?)
            }
            PoseSource::Tf { parent, child } => PoseReader::Tf {
                sub: subscription(&mut node, "/", "tf")?,
                parent: parent.clone(),
                child: child.clone(),
            },
        };
        let clock = match opts.use_sim_time {
            true => Some(subscription(&mut node, "/", "clock")?),
            false => None,
        };
        let params = parameter_client(&mut node, opts)?;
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
        }
        match &self.pose {
            PoseReader::Current(sub) => {
                while let Ok(Some((p, _))) = sub.take() {
                    fb.pose = Some(heard_pose(&p.pose, p.header.stamp, now));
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
                    }
                }
            }
        }
        if let Some(c) = &self.clock {
            while let Ok(Some((m, _))) = c.take() {
                let secs = m.clock.secs();
                fb.clock = Some(Heard {
                    value: secs,
                    stamp: secs,
                    at: now,
                });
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

    /// Asks the controller for these stiffnesses (`stiffness.trans_x` ... `rot_z`),
    /// and with `hand_frame`, for `hand_frame_control: false` (the wrench in the base
    /// frame); the answer is read by [`Link::stiffness_answer`].
    pub(crate) fn set_stiffness(&self, k: &Vector3<f64>, kappa: &Vector3<f64>, hand_frame: bool) {
        let names = ["trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"];
        let values = [k.x, k.y, k.z, kappa.x, kappa.y, kappa.z];
        let mut parameter: Vec<_> = names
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
        if hand_frame {
            parameter.push(
                Parameter {
                    name: "hand_frame_control".into(),
                    value: ParameterValue::Boolean(false),
                }
                .into(),
            );
        }
        let _ = self.params.send_request(SetParametersRequest { parameter });
    }

    /// The controller's latest answer to a parameter call, if one came: a refusal
    /// carries the controller's reason.
    pub(crate) fn stiffness_answer(&self) -> Option<Result<(), String>> {
        let mut last = None;
        while let Ok(Some((_, r))) = self.params.receive_response() {
            let refused: Vec<&str> = (r.results.iter())
                .filter(|x| !x.successful)
                .map(|x| x.reason.as_str())
                .collect();
            last = Some(if refused.is_empty() {
                Ok(())
            } else {
                Err(refused.join("; "))
            });
        }
        last
    }
}

fn publisher<M: Typed>(node: &mut Node, ns: &str, base: &str) -> Result<Publisher<M>, Ros2Error> {
    let topic = node
        .create_topic(&name(ns, base)?, M::type_name(), &command_qos())
        .map_err(dds("create a topic"))?;
    node.create_publisher(&topic, None).map_err(dds("publish"))
}

fn subscription<M: Typed + 'static>(
    node: &mut Node,
    ns: &str,
    base: &str,
) -> Result<Subscription<M>, Ros2Error> {
    let topic = node
        .create_topic(&name(ns, base)?, M::type_name(), &sensor_qos())
        .map_err(dds("create a topic"))?;
    node.create_subscription(&topic, None)
        .map_err(dds("subscribe"))
}

/// The controller's `set_parameters` service, in its middleware's request mapping.
fn parameter_client(
    node: &mut Node,
    opts: &Options,
) -> Result<Client<SetParametersRequest, SetParametersResponse>, Ros2Error> {
    let mapping = match opts.middleware {
        Middleware::FastDds => ServiceMapping::Enhanced,
        Middleware::CycloneDds => ServiceMapping::Cyclone,
    };
    node.create_client::<SetParametersRequest, SetParametersResponse>(
        mapping,
        &name(&opts.namespace, "set_parameters")?,
        &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
        command_qos(),
        command_qos(),
    )
    .map_err(dds("create the parameter client"))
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
