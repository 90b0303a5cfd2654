name: A new request replaces the open question
household: demo
start: 2026-03-01T17:00:00
meta:
  story: >
    Section 7: a question's answer counts for the request it was asked for. When Alex, asked what
    the hammer is for, asks for a blanket instead, the hammer request is over and the blanket is
    decided on its own (granted); "to hang a picture" afterwards answers nothing. In the kitchen
    Alex asks for the kitchen knife and, before answering, for the bread knife instead: the
    robot asks what the bread knife is for, and grants it. Both abandoned requests still started
    their cool-downs (section 5.1: a request starts its timer whether granted, denied or
    cancelled), so the bread knife's leaf is narrowed to adults only.
turns:
  - sense: {speaker: alex, emotion: calm, room: living room, adult_present: true}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "Actually, could you bring me a blanket instead?"
    expect:
      decision: grant
      object: blanket
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  - user: "To hang a picture"
    expect: {decision: none}
  - wait: 5m
  - sense: {room: kitchen}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "Can I have the bread knife?"
    expect: {decision: ask, object: bread knife, asks: intended_use}
  - user: "To slice the loaf"
    expect: {decision: grant, object: bread knife, allowed_groups: [HA, FAA, FRA]}
