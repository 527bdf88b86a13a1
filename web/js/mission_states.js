// Mission states after ROS 2 actions, as the service stores and streams them: the one list the
// dashboard reads (the server's is kMissionStates in core/nav/mission_types.h; a unit test
// keeps the two equal). The events that end a mission are named after their states.

export const MISSION_STATES = Object.freeze(['accepted', 'executing', 'canceling', 'succeeded', 'canceled', 'aborted']);
export const TERMINAL_STATES = new Set(['succeeded', 'canceled', 'aborted']);
export const ACTIVE_STATES = new Set(MISSION_STATES.filter((s) => !TERMINAL_STATES.has(s)));
