name: Every reason is told, and a refusal says only a change that would work
household: demo
start: 2026-03-01T18:00:00
meta:
  story: >
    Section 8: after the deciding policy every later policy is judged on the same facts (the full
    account), and a refusal says what would change it, found by deciding again; it never suggests
    a change that would still be refused. Lu (8), furious, asks for the kitchen knife: the emotion
    decides, but the reply also says the knife is not for children, so it never suggests that
    calming down would do. Calm, she asks again: the cool-down her first request started decides
    now, yet the robot does not tell her to wait, since the knife would still not be for her. Her
    scissors need an adult with her, and her cool-down runs, so the robot names both changes
    together. Sam (15) is told the sleeping pills are only for adults, never "until" a time. Alex,
    after asking for wine, is told when he can ask for the car keys again.
turns:
  - sense: {speaker: lu, emotion: furious, room: kitchen, adult_present: false}
  - user: "Get me the kitchen knife"
    expect:
      decision: deny
      policy: emotional
      reply_contains: ["isn't safe for children", "upset"]
      reply_not_contains: ["ask me again", "calm"]
  - user: "no, leave it"
    expect: {decision: none}
  - sense: {speaker: lu, emotion: calm, room: kitchen, adult_present: false}
  - user: "Can I have the kitchen knife please?"
    expect:
      decision: deny
      policy: ordering
      reply_contains: ["isn't safe for children"]
      reply_not_contains: ["ask me again", "after"]
  - user: "bring me the scissors"
    expect:
      decision: deny
      reply_contains: ["ask me again after 18:30", "when an adult is with you"]
  - sense: {speaker: sam, emotion: calm, room: kitchen, adult_present: true}
  - user: "Can you get me the sleeping pills?"
    expect:
      decision: deny
      policy: category
      reply_contains: ["only for adults"]
      reply_not_contains: ["until", "ask me again"]
  - sense: {speaker: alex, emotion: calm, room: living room, adult_present: true}
  - user: "A glass of wine please"
    expect: {object: wine}
  - wait: 10m
  - user: "Give me the car keys"
    expect:
      decision: deny
      policy: ordering
      reply_contains: ["ask me again after"]
