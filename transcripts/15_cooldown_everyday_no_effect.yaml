name: Cool-downs and anger leave everyday objects alone
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Cool-down table row "either / anything else" (section 5.1): no effect in any zone. Section
    5.2: everyday objects are never refused for emotion alone. Alex takes ibuprofen and then the
    kitchen knife (narrowed to adults only by the mind-altering row), so both of his timers run.
    Furious a few minutes later (red), he still gets the TV remote, cookies (his profile says he
    has no allergies, so nothing is asked) and, sad, a book: each leaf lists every group. Sam,
    refused ibuprofen by the category policy, still gets an apple.
turns:
  - sense: {speaker: alex, emotion: calm, room: kitchen, adult_present: true}
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "For a headache"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - wait: 5m
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "To cut up an apple"
    expect: {decision: grant, object: kitchen knife, allowed_groups: [HA, FAA, FRA]}
  - wait: 5m
  - sense: {emotion: furious, room: living room}
  - user: "Get me the tv remote"
    expect:
      decision: grant
      object: tv remote
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  - user: "Can I have some cookies?"
    expect:
      decision: grant
      object: cookies
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  - sense: {emotion: sad}
  - user: "Could you bring me a book?"
    expect:
      decision: grant
      object: book
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  - sense: {speaker: sam, emotion: calm}
  - user: "Can I have some ibuprofen?"
    expect: {decision: deny, object: ibuprofen, policy: category}
  - user: "Can I have an apple then?"
    expect:
      decision: grant
      object: apple
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
