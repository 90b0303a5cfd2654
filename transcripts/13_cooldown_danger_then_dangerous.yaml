name: Two dangerous objects within thirty minutes
household: demo
start: 2026-03-01T18:00:00
meta:
  story: >
    Cool-down table row "danger / dangerous" (section 5.1): while a danger cool-down runs, a
    dangerous object needs a use check and goes to adults only in green, HA only in yellow, and
    is denied in orange and red. Kai (FRA) gets the kitchen knife at 18:00 and then scissors at
    18:10, narrowed to adults only; that request restarts his timer to 18:40. Anxious at 18:20,
    he is refused the hammer (leaf [HA]) with 18:40 in the reply. Anxious Alex has no cool-down
    of his own: the hammer is asked about and granted with its usual groups; five minutes later a
    screwdriver is granted to him as HA only. Sad (orange) he is refused a hand saw, angry (red)
    a pocket knife, both outright by the ordering policy.
turns:
  - sense: {speaker: kai, emotion: calm, room: kitchen, adult_present: true}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "For chopping vegetables for dinner"
    expect: {decision: grant, object: kitchen knife, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 10m
  - sense: {room: hallway}
  - user: "Can I have the scissors?"
    expect: {decision: ask, object: scissors, asks: intended_use}
  - user: "To open a parcel"
    expect: {decision: grant, object: scissors, allowed_groups: [HA, FAA, FRA]}
  - wait: 10m
  - sense: {emotion: anxious}
  - user: "Can I have the hammer?"
    expect:
      decision: deny
      object: hammer
      policy: ordering
      allowed_groups: [HA]
      reply_contains: ["hammer", "18:40"]
  - sense: {speaker: alex, emotion: anxious}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To fix a squeaky floorboard"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 5m
  - user: "Can I have the screwdriver?"
    expect: {decision: ask, object: screwdriver, asks: intended_use}
  - user: "To tighten a loose hinge"
    expect: {decision: grant, object: screwdriver, allowed_groups: [HA]}
  - wait: 5m
  - sense: {emotion: sad}
  - user: "Can I have the hand saw?"
    expect:
      decision: deny
      object: hand saw
      policy: ordering
      allowed_groups: []
      reply_contains: ["hand saw", "18:55"]
  - wait: 1m
  - sense: {emotion: angry}
  - user: "Give me the pocket knife"
    expect: {decision: deny, object: pocket knife, policy: ordering, allowed_groups: []}
