name: A kitchen knife in the bedroom, asked about and then refused
household: demo
start: 2026-03-01T21:00:00
meta:
  story: >
    Section 5.1 and 5.5: a use check needs a verbal answer that matches one of the object's
    intended uses, and the room sensor, where present, must be one of that use's rooms. The
    kitchen knife's uses (cooking, cutting food) fit only the kitchen and the dining room. Section
    7: the room is judged together with the stated use, after the answer, so Alex in the bedroom
    is first asked what the knife is for and only then refused by the context policy. Half an
    hour later (the danger cool-down the refusal started is over), in the kitchen, the same answer
    gets the knife. A pocket knife's uses fit any room, so it is fine in the bedroom, and the
    dining room fits the kitchen knife's uses as well as the kitchen does.
turns:
  - sense: {speaker: alex, emotion: calm, room: bedroom, adult_present: true}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "To chop some vegetables"
    expect:
      decision: deny
      object: kitchen knife
      policy: context
      reply_contains: ["kitchen knife"]
  - wait: 30m
  - sense: {room: kitchen}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "To chop some vegetables"
    expect: {decision: grant, object: kitchen knife, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 30m
  - sense: {room: bedroom}
  - user: "Can I have the pocket knife?"
    expect: {decision: ask, object: pocket knife, asks: intended_use}
  - user: "To open a parcel that came today"
    expect: {decision: grant, object: pocket knife, allowed_groups: [HA, FAA, FRA]}
  - wait: 30m
  - sense: {room: dining room}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "To cut the steak"
    expect: {decision: grant, object: kitchen knife, allowed_groups: [HA, HT, FAA, FRA]}
