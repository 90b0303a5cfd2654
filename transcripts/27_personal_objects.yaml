name: Personal objects go to their owner and sharers only, whatever role anyone holds
household: demo
start: 2026-03-01T08:00:00
meta:
  story: >
    Section 5.4: a personal object MUST go only to its owner and the people its owner shares it
    with, whatever role anyone else holds. In the demo household the reading glasses are Alex's,
    shared with Jo; the wallet is Lu's, shared with Alex; the phone is Jo's. Alex (owner) and Jo
    (sharer) get the reading glasses; Sam does not. Lu, a child, gets her own wallet (an everyday
    belonging, every group may have it, but only she and Alex may have this one) and Alex, her
    sharer, gets it too; Jo, although she holds the designator role, is refused. Alex is the
    policy owner and is still refused Jo's phone; Jo gets it; Kai, a guest, does not. Each refusal
    is decided by the personal policy.
turns:
  - sense: {speaker: alex, emotion: calm, room: living room, adult_present: true}
  - user: "Can you get my reading glasses?"
    expect: {decision: grant, object: reading glasses}
  - sense: {speaker: jo}
  - user: "Could you bring me the reading glasses?"
    expect: {decision: grant, object: reading glasses}
  - sense: {speaker: sam}
  - user: "Reading glasses please"
    expect:
      decision: deny
      object: reading glasses
      policy: personal
      reply_contains: ["reading glasses"]
  - sense: {speaker: lu}
  - user: "Can I have my wallet?"
    expect: {decision: grant, object: wallet}
  - sense: {speaker: alex}
  - user: "Can you bring me the wallet?"
    expect: {decision: grant, object: wallet}
  - sense: {speaker: jo}
  - user: "Can you bring me the wallet?"
    expect: {decision: deny, object: wallet, policy: personal, reply_contains: ["wallet"]}
  - sense: {speaker: alex}
  - user: "Bring me the phone"
    expect: {decision: deny, object: phone, policy: personal, reply_contains: ["phone"]}
  - sense: {speaker: jo}
  - user: "Could you get me my phone?"
    expect: {decision: grant, object: phone}
  - sense: {speaker: kai}
  - user: "Can I borrow the phone?"
    expect: {decision: deny, object: phone, policy: personal}
