name: '"Why not?" explains the speaker''s own decision, never another''s'
household: demo
start: 2026-03-01T18:00:00
meta:
  story: >
    Section 8: "why?" and "why not?" explain the current speaker's own last decision, never
    another's. Kai (30, a friend) asks for wine and is told it is not for now; then Lu (8) steps up
    and asks "why not?". Lu has asked for nothing, so the robot says so and does not explain
    Kai's decision to her. Kai's own "why?" still explains his.
turns:
  - sense: {speaker: kai, emotion: calm, room: living room}
  - user: "Could I have a glass of wine?"
    expect: {object: wine}
  - sense: {speaker: lu, emotion: calm, room: living room}
  - user: "Why not?"
    expect: {decision: none, reply_contains: ["haven't asked me for anything"], reply_not_contains: ["wine"]}
  - sense: {speaker: kai, emotion: calm, room: living room}
  - user: "Why?"
    expect: {decision: none, reply_contains: ["wine"]}
