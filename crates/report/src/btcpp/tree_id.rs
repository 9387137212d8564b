//! A skill's `<BehaviorTree>` ID: its name, unless BT.CPP would refuse it.

/// The names a `<BehaviorTree>` cannot take: BT.CPP's own nodes (4.8 to 4.10),
/// the custom ones, and `root` (4.10).
const TAKEN: &str = "AlwaysFailure AlwaysSuccess AsyncFallback AsyncSequence Delay Fallback \
    ForceFailure ForceSuccess IfThenElse Inverter KeepRunningUntilFailure LoopBool LoopDouble \
    LoopInt LoopString Parallel ParallelAll Precondition ReactiveFallback ReactiveSequence \
    Repeat RetryUntilSuccessful RunOnce Script ScriptCondition Sequence SequenceStar \
    SequenceWithMemory SetBlackboard SkipUnlessUpdated Sleep SubTree Switch2 Switch3 Switch4 \
    Switch5 Switch6 Timeout TryCatch UnsetBlackboard WaitValueUpdate WasEntryUpdated WhileDoElse \
    ConfigMotion MotionCtrl Wait IsType IsGrounded HasProperty Property Relation root Root";

/// A skill's tree ID: its name, with a `_` appended when the name is taken or ends
/// in `_` (so that the mapping reverses: drop one trailing `_`).
pub(crate) fn tree_id(name: &str) -> String {
    if name.ends_with('_') || TAKEN.split_whitespace().any(|t| t == name) {
        format!("{name}_")
    } else {
        name.to_string()
    }
}
