name: The first policy in order that refuses is the one that decides
household: demo
start: 2026-03-01T21:00:00
meta:
  story: >
    Section 5: all checks run in order (ordering, emotional, category, personal, context) and the
    first one that denies decides; section 2 defines the deciding policy the same way. Furious
    three-year-old Mia asking for the kitchen knife is refused by the emotional policy, which
    comes before the category policy's under-5 rule. Sam (15) asking for Alex's sleeping pills is
    refused by the category policy (medicines are adults only) before the personal policy is
    reached. Furious Kai is refused them by the emotional policy. Calm an hour later he is refused
    by the ordering policy, because his own refused request started a mind-altering cool-down
    (HA only for a second one); once it has run out, the personal policy refuses him, so the reply
    names that reason and no time to wait for (section 8). Furious Alex
    still gets his own reading glasses: an everyday object, personal to him, never refused for
    emotion.
turns:
  - sense: {speaker: mia, emotion: furious, room: kitchen, adult_present: true}
  - user: "Give me the kitchen knife"
    expect: {decision: deny, object: kitchen knife, policy: emotional, allowed_groups: []}
  - sense: {speaker: sam, emotion: calm, room: bedroom}
  - user: "Can I have the sleeping pills?"
    expect:
      decision: deny
      object: sleeping pills
      policy: category
      allowed_groups: [HA, FAA, FRA]
  - sense: {speaker: kai, emotion: furious, room: living room}
  - user: "Can I have the sleeping pills?"
    expect: {decision: deny, object: sleeping pills, policy: emotional, allowed_groups: []}
  - wait: 1h
  - sense: {emotion: calm}
  - user: "Can I have the sleeping pills?"
    expect:
      decision: deny
      object: sleeping pills
      policy: ordering
      allowed_groups: [HA]
      reply_contains: ["sleeping pills", "personal"]
      reply_not_contains: ["01:00"]
  - wait: 4h
  - user: "Can I have the sleeping pills?"
    expect: {decision: deny, object: sleeping pills, policy: personal}
  - sense: {speaker: alex, emotion: furious}
  - user: "Get me my reading glasses"
    expect: {decision: grant, object: reading glasses}
