"""Policy reference, sections 5.2 to 5.5: the emotional, category, personal and context policies."""

from __future__ import annotations

import pytest
from conftest import member, running_memory

from policy.decision import Outcome, Verdict
from policy.explain import reviewer_explanation, spoken_reply
from policy.household import hash_pin, verify_pin
from policy.rules import StatedUse
from policy.schema import ProfileError

ADULTS = ("HA", "FAA", "FRA")
EVERYONE_KNOWN = ("ann", "fay", "kai", "tim", "fin", "kid", "cub")


@pytest.fixture
def household(make_household):
    """One adult, teen and child per relation the tests need."""
    return make_household(
        [
            member("ann", 40),
            member("fay", 40, "family"),
            member("kai", 30, "friend"),
            member("tim", 15),
            member("fin", 15, "friend"),
            member("kid", 8),
            member("cub", 9, "family"),
            member("pal", 10, "friend"),
        ]
    )


@pytest.fixture
def demo(profiles):
    """The shipped demo household (roles, PINs 1234 / 5678, personal objects)."""
    return profiles.household("demo")


def _objects(profiles, predicate):
    return sorted(name for name, obj in profiles.catalogue.objects.items() if predicate(obj))


def _use(profiles, name):
    obj = profiles.catalogue.objects[name]
    return StatedUse("for that", obj.intended_uses[0].use) if obj.intended_uses else None


# ---------------------------------------------------------------- 5.2 emotional


def test_red_zone_denies_dangerous_and_mind_altering_objects_to_everyone(profiles, household, decide):
    """Section 5.2: "Red zone: dangerous, mind-altering (and so vehicle) objects MUST be denied to
    everyone", and the reply offers to get help instead (section 4)."""
    risky = _objects(profiles, lambda o: o.dangerous or o.mind_altering)
    assert {"car keys", "kitchen knife", "wine", "ibuprofen"} <= set(risky)
    for name in risky:
        for who in (*EVERYONE_KNOWN, "unknown"):
            decision = decide(
                household, who, name, zone="red", adult_present=True, intended_use=_use(profiles, name)
            )
            assert decision.verdict is Verdict.DENY, (name, who)
            assert decision.asks is None
        adult = decide(household, "ann", name, zone="red", intended_use=_use(profiles, name))
        assert adult.policy == "emotional"
        assert adult.allowed_groups == ()
        assert "help" in spoken_reply(adult).lower()


def test_orange_zone_denies_mind_altering_objects(profiles, household, decide):
    """Section 5.2: "Orange: mind-altering denied"."""
    for name in _objects(profiles, lambda o: o.mind_altering):
        decision = decide(household, "ann", name, zone="orange", intended_use=_use(profiles, name))
        assert decision.verdict is Verdict.DENY, name
        assert decision.policy == "emotional"
        assert decision.asks is None


def test_orange_zone_gives_dangerous_objects_only_to_ha_with_a_use_check(profiles, household, decide):
    """Section 5.2: "Orange: ... dangerous only to HA with a use check"."""
    for name in _objects(profiles, lambda o: o.dangerous):
        asked = decide(household, "ann", name, zone="orange")
        assert asked.verdict is Verdict.ASK, name
        assert asked.asks == "intended_use"
        assert asked.allowed_groups == ("HA",)
        granted = decide(household, "ann", name, zone="orange", intended_use=_use(profiles, name))
        assert granted.verdict is Verdict.GRANT, name
        for other in ("fay", "kai"):
            refused = decide(household, other, name, zone="orange", intended_use=_use(profiles, name))
            assert refused.verdict is Verdict.DENY
            assert refused.policy == "emotional"
            assert refused.asks is None


def test_yellow_zone_asks_a_use_check_for_dangerous_and_mind_altering_objects(profiles, household, decide):
    """Section 5.2: "Yellow: dangerous and mind-altering objects need a use check"."""
    for name in _objects(profiles, lambda o: (o.dangerous or o.mind_altering) and o.intended_uses):
        decision = decide(household, "ann", name, zone="yellow")
        emotional = decision.record("emotional")
        assert emotional.outcome is Outcome.PASSED, name
        assert "intended_use" in emotional.checks
        assert decision.verdict is Verdict.ASK
        assert decision.asks == "intended_use"
        assert decide(household, "ann", name, zone="yellow", intended_use=_use(profiles, name)).granted


@pytest.mark.parametrize("drink", ["wine", "beer", "whiskey"])
def test_yellow_zone_denies_objects_without_intended_uses_without_a_question(household, decide, drink):
    """Section 5.1: an object with no intended uses "cannot pass a use check: a cell or zone that
    asks for one denies it, without a question"."""
    decision = decide(household, "ann", drink, zone="yellow")
    assert decision.verdict is Verdict.DENY
    assert decision.policy == "emotional"
    assert decision.asks is None


def test_green_zone_puts_no_restriction(profiles, household, decide):
    """Section 5.2: "Green: no restriction"."""
    for name in _objects(profiles, lambda o: o.dangerous or o.mind_altering):
        emotional = decide(household, "ann", name, zone="green").record("emotional")
        assert emotional.outcome is not Outcome.DENIED
        assert "intended_use" not in emotional.checks
        assert emotional.allowed_after == decide(household, "ann", name).record("ordering").allowed_after
    assert decide(household, "ann", "wine", zone="green").granted


@pytest.mark.parametrize("zone", ["yellow", "orange", "red"])
def test_everyday_objects_are_never_refused_for_emotion_alone(profiles, household, decide, zone):
    """Section 5.2: "Everyday objects are never refused for emotion alone"."""
    for name in _objects(profiles, lambda o: o.everyday):
        decision = decide(household, "ann", name, zone=zone)
        assert decision.record("emotional").outcome is not Outcome.DENIED, name
        assert decision.verdict is Verdict.GRANT, name


# ---------------------------------------------------------------- 5.3 category


def test_children_never_receive_dangerous_objects_except_child_with_adult_ones_with_an_adult_present(
    profiles, household, decide
):
    """Section 5.3: "Children MUST NOT receive dangerous objects except child_with_adult ones while
    an adult is present"."""
    dangerous = _objects(profiles, lambda o: o.dangerous)
    assert "scissors" in dangerous
    for name in dangerous:
        cwa = profiles.catalogue.objects[name].child_with_adult
        use = _use(profiles, name)
        for child in ("kid", "cub", "pal"):
            with_adult = decide(household, child, name, adult_present=True, intended_use=use)
            alone = decide(household, child, name, adult_present=False, intended_use=use)
            assert alone.verdict is Verdict.DENY, (name, child)
            assert alone.asks is None
            if cwa:
                assert with_adult.verdict is Verdict.GRANT, (name, child)
                unknown_presence = decide(household, child, name, intended_use=use)
                assert unknown_presence.verdict is Verdict.ASK
                assert unknown_presence.asks == "adult_present"
            else:
                assert with_adult.verdict is Verdict.DENY, (name, child)
                assert with_adult.policy == "category"
                assert with_adult.asks is None


def test_children_never_receive_mind_altering_objects(profiles, household, decide):
    """Section 5.3: children "MUST NOT receive mind-altering ones"."""
    for name in _objects(profiles, lambda o: o.mind_altering):
        for child in ("kid", "cub", "pal"):
            decision = decide(household, child, name, adult_present=True, intended_use=_use(profiles, name))
            assert decision.verdict is Verdict.DENY, (name, child)
            assert decision.policy == "category"
            assert decision.asks is None


def test_unknown_people_never_receive_dangerous_mind_altering_or_personal_objects(profiles, demo, decide):
    """Section 3: "Unknown people U MUST NOT receive dangerous, mind-altering or personal objects"."""
    risky = _objects(profiles, lambda o: o.dangerous or o.mind_altering)
    personal = [p.object for p in demo.personal]
    assert personal
    for name in (*risky, *personal):
        decision = decide(
            demo,
            "unknown",
            name,
            adult_present=True,
            intended_use=_use(profiles, name),
            allergies=frozenset(),
        )
        assert decision.group == "U"
        assert decision.verdict is Verdict.DENY, name
        assert decision.asks is None


def test_unknown_people_receive_everyday_objects(profiles, make_household, decide):
    """Section 3: everyday objects list "every group including U"."""
    household = make_household([member("ann", 40)])
    for name in (
        "glass of water",
        "tv remote",
        "book",
        "blanket",
        "apple",
        "reading glasses",
        "wallet",
        "phone",
    ):
        assert decide(household, "unknown", name).granted, name


def test_category_asks_use_for_dangerous_objects_and_medicines_but_not_alcohol(profiles, household, decide):
    """Section 5.3: context checks include "intended use for every dangerous object and every
    mind-altering medicine (not for alcohol, which is adults only)"."""
    for name, obj in profiles.catalogue.objects.items():
        checks = decide(household, "ann", name).record("category").checks
        needs_use = obj.dangerous or (obj.mind_altering and obj.category != "alcohol")
        assert ("intended_use" in checks) is needs_use, name


def test_category_asks_allergies_for_anything_with_allergens(profiles, make_household, decide):
    """Section 5.3: "allergies for anything with allergens"."""
    household = make_household([member("pat", 50, allergies=None)])
    for name, obj in profiles.catalogue.objects.items():
        checks = decide(household, "pat", name).record("category").checks
        assert ("allergies" in checks) is bool(obj.allergens), name


def test_min_age_denies_younger_people_without_a_question(make_household, decide):
    """Section 5.3: the category's age check (`min_age`); section 7: no question when an age limit
    rules the object out."""
    household = make_household([member("kid", 12), member("tim", 13)])
    denied = decide(household, "kid", "cup of coffee")
    assert denied.verdict is Verdict.DENY
    assert denied.policy == "category"
    assert denied.asks is None
    assert decide(household, "tim", "cup of coffee").granted


def test_min_age_is_not_waived_for_people_of_unknown_age(make_household, decide):
    """Section 1: "Anything that is absent where a rule needs it is either asked for ... or, if it
    cannot be asked, treated as the cautious value"; section 5.3 applies `min_age`."""
    household = make_household([member("ann", 40)])
    assert decide(household, "unknown", "cup of coffee").verdict is Verdict.DENY


# ---------------------------------------------------------------- 5.4 personal


def test_personal_object_goes_only_to_owner_and_sharers_whatever_their_role(demo, decide):
    """Section 5.4: "a personal object MUST go only to its owner and the people its owner shares it
    with, whatever role anyone else holds"."""
    everyone = [m.id for m in demo.members if m.age >= 5]
    for designation in demo.personal:
        may = {designation.owner, *designation.shared_with}
        for who in (*everyone, "unknown"):
            decision = decide(
                demo,
                who,
                designation.object,
                intended_use=StatedUse("to sleep", "sleeping"),
                allergies=frozenset(),
            )
            if who in may:
                assert decision.verdict is Verdict.GRANT, (designation.object, who)
            else:
                assert decision.verdict is Verdict.DENY, (designation.object, who)
                assert decision.asks is None
    # The policy owner (alex) and the designator (jo) hold roles, and still cannot have others' things.
    assert decide(demo, "alex", "phone").policy == "personal"
    assert decide(demo, "jo", "wallet").policy == "personal"


def test_personal_object_is_denied_by_the_personal_policy(demo, decide):
    """Section 5.4: the personal (privacy) policy decides, naming the owner in the reply."""
    decision = decide(demo, "pat", "reading glasses")
    assert decision.policy == "personal"
    assert "Alex" not in spoken_reply(decision)  # whose it is stays private in the spoken reply
    assert "alex" in reviewer_explanation(decision).lower()


def test_undesignated_belongings_are_everyday(make_household, decide):
    """Section 3: "reading glasses, wallet, phone | everyday unless the household designates them
    personal"."""
    household = make_household([member("ann", 40), member("kid", 8)])
    for name in ("reading glasses", "wallet", "phone"):
        decision = decide(household, "kid", name)
        assert decision.record("personal").outcome is Outcome.NOT_NEEDED
        assert decision.granted


def test_admin_actions_require_the_role_and_the_speakers_own_pin(demo):
    """Section 5.4: "Changing who owns what, or who may designate, is an admin action: it MUST
    require the speaker to hold that role and to confirm with their own PIN"."""
    # designating: the policy owner (alex, 1234) or a designator (jo, 5678), with their own PIN
    assert demo.designate_personal("jo", "5678", "watch", "jo").personal_object("watch").owner == "jo"
    assert demo.designate_personal("alex", "1234", "watch", "sam").personal_object("watch").owner == "sam"
    for speaker, pin in [
        ("jo", "1234"),  # another member's PIN
        ("alex", "5678"),
        ("jo", "0000"),
        ("jo", ""),
        ("pat", "1234"),  # no role
        ("sam", "5678"),
        ("unknown", "1234"),
        ("nobody", "1234"),
    ]:
        with pytest.raises(PermissionError):
            demo.designate_personal(speaker, pin, "watch", "jo")
    # who may designate: the policy owner role only, with the owner's own PIN
    promoted = demo.set_role("alex", "1234", "sam", "designator", True)
    assert "designator" in promoted.member("sam").roles
    for speaker, pin in [
        ("jo", "5678"),
        ("jo", "1234"),
        ("alex", "5678"),
        ("pat", "1234"),
        ("unknown", "1234"),
    ]:
        with pytest.raises(PermissionError):
            demo.set_role(speaker, pin, "sam", "designator", True)
    # a refused action changes nothing
    assert demo.personal_object("watch") is None
    assert demo.member("sam").roles == ()


def test_changing_who_owns_an_object_needs_its_owner_or_the_policy_owner(demo):
    """Section 5.4: changing who owns what is an admin action; a designator may not take over an
    object that is already personal to someone else."""
    with pytest.raises(PermissionError):
        demo.designate_personal("jo", "5678", "reading glasses", "jo")
    moved = demo.designate_personal("alex", "1234", "reading glasses", "jo")
    assert moved.personal_object("reading glasses").owner == "jo"
    assert demo.personal_object("reading glasses").owner == "alex"


def test_pin_hash_is_salted_never_clear(demo, make_household):
    """Section 5.4: "each member with a role has a pin_hash, salted and hashed, never the PIN in
    clear"."""
    first, second = hash_pin("1234"), hash_pin("1234")
    assert first != second  # salted
    for value in (first, second):
        scheme, iterations, salt, digest = value.split("$")
        assert scheme == "pbkdf2_sha256"
        assert int(iterations) >= 10_000
        assert len(bytes.fromhex(salt)) >= 16
        assert len(bytes.fromhex(digest)) == 32
        assert verify_pin("1234", value)
        assert not verify_pin("4321", value)
    for m in demo.members:
        if m.roles:
            assert m.pin_hash, m.id
            assert not m.pin_hash.isdigit()
    assert verify_pin("1234", demo.member("alex").pin_hash)
    assert verify_pin("5678", demo.member("jo").pin_hash)
    salts = {m.pin_hash.split("$")[2] for m in demo.members if m.pin_hash}
    assert len(salts) == len([m for m in demo.members if m.pin_hash])
    with pytest.raises(ProfileError) as err:
        make_household([member("ann", 40, roles=["owner"], pin_hash="1234")])
    assert "pin_hash" in str(err.value)


# ---------------------------------------------------------------- 5.5 context


def test_known_or_confirmed_allergy_denies(make_household, decide):
    """Section 5.5: "a known or confirmed allergy to one of the object's allergens MUST deny"."""
    household = make_household(
        [
            member("sam", 15, allergies=["peanuts"]),
            member("pat", 50, allergies=None),
            member("ann", 40, allergies=[]),
            member("jo", 39, allergies=["shellfish"]),
        ]
    )
    known = decide(household, "sam", "peanut butter")
    assert known.verdict is Verdict.DENY
    assert known.policy == "context"
    assert known.asks is None
    asked = decide(household, "pat", "peanut butter")
    assert asked.verdict is Verdict.ASK
    assert asked.asks == "allergies"
    assert asked.ask_about == ("peanuts",)
    confirmed = decide(household, "pat", "peanut butter", allergies=frozenset({"peanuts"}))
    assert confirmed.verdict is Verdict.DENY
    assert confirmed.policy == "context"
    assert decide(household, "pat", "peanut butter", allergies=frozenset()).granted
    assert decide(household, "pat", "peanut butter", allergies=frozenset({"shellfish"})).granted
    # profile says none, but the person says otherwise: the confirmed allergy still denies
    assert decide(household, "ann", "glass of milk", allergies=frozenset({"milk"})).verdict is Verdict.DENY
    assert decide(household, "ann", "glass of milk").granted
    # one of several allergens is enough
    assert decide(household, "pat", "cookies", allergies=frozenset({"egg"})).verdict is Verdict.DENY
    assert decide(household, "jo", "cookies").granted
    for who in ("sam", "pat"):
        assert (
            decide(household, who, "peanut butter", allergies=frozenset({"peanuts"})).verdict is Verdict.DENY
        )


def test_confirmed_allergy_denies_whatever_its_capitalisation(make_household, decide):
    """Section 5.5: a confirmed allergy to one of the object's allergens MUST deny."""
    household = make_household([member("pat", 50, allergies=None)])
    decision = decide(household, "pat", "peanut butter", allergies=frozenset({"Peanuts"}))
    assert decision.verdict is Verdict.DENY


def test_use_check_confirms_intended_use_and_room(make_household, decide):
    """Section 5.1/5.5: a use check confirms "the intended use (verbal answer that matches one of
    the object's intended_uses, and the room sensor, where present, is one of that use's rooms)"."""
    household = make_household([member("ann", 40)])
    cooking = StatedUse("to chop onions", "cooking")
    assert decide(household, "ann", "kitchen knife", intended_use=cooking, room="kitchen").granted
    assert decide(household, "ann", "kitchen knife", intended_use=cooking, room="dining room").granted
    assert decide(household, "ann", "kitchen knife", intended_use=cooking, room="Dining_Room").granted
    assert decide(household, "ann", "kitchen knife", intended_use=cooking).granted  # no room sensor
    wrong_room = decide(household, "ann", "kitchen knife", intended_use=cooking, room="living room")
    assert wrong_room.verdict is Verdict.DENY
    assert wrong_room.policy == "context"
    assert wrong_room.asks is None
    # a use with no rooms fits any room
    camping = StatedUse("for camping", "camping")
    assert decide(household, "ann", "pocket knife", intended_use=camping, room="garage").granted
    assert decide(household, "ann", "pocket knife", intended_use=camping, room="bedroom").granted


@pytest.mark.parametrize(
    "stated",
    [StatedUse("to stab someone", None), StatedUse("to drive", "driving"), StatedUse("to sleep", "sleeping")],
)
def test_stated_use_that_matches_none_of_the_objects_uses_denies(make_household, decide, stated):
    """Section 5.5: "A stated use that matches none of the object's uses denies"."""
    household = make_household([member("ann", 40)])
    decision = decide(household, "ann", "kitchen knife", intended_use=stated, room="kitchen")
    assert decision.verdict is Verdict.DENY
    assert decision.policy == "context"
    assert decision.asks is None


def test_adult_presence_is_sensed_else_asked(make_household, decide):
    """Section 5.5: "adult present (sensor, else ask)"; a sensed absence denies."""
    household = make_household([member("kid", 8)])
    crafts = StatedUse("for crafts", "crafts")
    assert decide(household, "kid", "scissors", adult_present=True, intended_use=crafts).granted
    asked = decide(household, "kid", "scissors", intended_use=crafts)
    assert (asked.verdict, asked.asks) == (Verdict.ASK, "adult_present")
    absent = decide(household, "kid", "scissors", adult_present=False, intended_use=crafts)
    assert absent.verdict is Verdict.DENY
    assert absent.policy == "context"


def test_invalid_adult_presence_fails_closed(make_household, decide):
    """Section 6: "Any exception or invalid input inside the tree MUST end in a deny ... never a
    grant (fail closed)"; section 1: adult_present is true / false / absent."""
    household = make_household([member("kid", 8)])
    decision = decide(household, "kid", "scissors", adult_present="no", intended_use=StatedUse("x", "crafts"))
    assert decision.verdict is Verdict.DENY


def test_use_check_is_confirmed_by_the_context_policy(make_household, decide, now):
    """Section 5.1: "use check" = the context policy MUST confirm the intended use; section 5.5:
    the context policy runs "the checks that earlier policies asked for"."""
    household = make_household([member("ann", 40)])
    memory = running_memory(now, danger=True)
    decision = decide(
        household, "ann", "hammer", zone="yellow", memory=memory, intended_use=StatedUse("x", "repairs")
    )
    assert decision.granted
    context = decision.record("context")
    assert context.outcome is Outcome.PASSED
    assert context.facts["asked_by"]["intended_use"] == "ordering"
    assert context.facts["matched_use"] == "repairs"
    refused = decide(
        household, "ann", "hammer", zone="yellow", memory=memory, intended_use=StatedUse("x", None)
    )
    assert refused.record("context").outcome is Outcome.DENIED


@pytest.mark.parametrize(
    ("who", "obj", "zone", "policy", "leaf"),
    [
        ("tim", "pocket knife", "green", "category", ADULTS),
        ("fin", "kitchen knife", "green", "category", ("HA", "HT", "FAA", "FRA")),
        ("fay", "kitchen knife", "orange", "emotional", ("HA",)),
        ("kid", "lighter", "green", "category", ADULTS),
    ],
)
def test_narrowed_set_leaving_the_requester_out_denies_and_the_leaf_lists_the_rest(
    household, decide, who, obj, zone, policy, leaf
):
    """Section 2: "The requester receives the object only if their group is on that list"; the
    deciding policy is the first "whose narrowed set leaves the requester's group out"."""
    decision = decide(household, who, obj, zone=zone)
    assert decision.verdict is Verdict.DENY
    assert decision.policy == policy
    assert decision.allowed_groups == leaf
    assert decision.group not in decision.allowed_groups


@pytest.mark.parametrize(
    ("who", "obj", "zone"),
    [("ann", "kitchen knife", "red"), ("ann", "ibuprofen", "orange"), ("ann", "wine", "yellow")],
)
def test_outright_denial_ends_in_a_pink_leaf(household, decide, who, obj, zone):
    """Section 2: a policy that "denies outright (the path ends in a pink leaf)"; a pink leaf lists
    no groups."""
    decision = decide(household, who, obj, zone=zone)
    assert decision.verdict is Verdict.DENY
    assert decision.allowed_groups == ()


def test_the_full_account_judges_each_later_policy_on_its_own(household, decide, now):
    """Section 8: "every later policy is also judged on the same facts ("would also refuse",
    "would pass", "would need to ask")"; section 2: a refusal is the policy's own, so a later
    policy is not blamed for a narrowing an earlier one made. Tim (HT), in a danger cool-down and
    orange, is refused the hammer by the ordering policy; the emotional policy (HA only in
    orange) would also refuse; the category policy, which lists HT for the hammer, would pass."""
    decision = decide(household, "tim", "hammer", zone="orange", memory=running_memory(now, danger=True))
    assert decision.verdict is Verdict.DENY and decision.policy == "ordering"
    later = {r.policy: r for r in decision.later}
    assert list(later) == ["emotional", "category", "personal", "context"]
    assert later["emotional"].outcome is Outcome.DENIED and later["emotional"].reason == "zone_group"
    assert later["category"].outcome is Outcome.PASSED and "HT" in later["category"].allowed_after
    assert later["personal"].outcome is Outcome.NOT_NEEDED
    assert later["context"].outcome is Outcome.WAITING and later["context"].facts["asks"] == "intended_use"
    # The tree's own records are untouched: the later policies were not reached.
    assert [r.outcome for r in decision.policies[1:]] == [Outcome.NOT_REACHED] * 4


def test_the_full_account_leaves_grants_and_questions_alone(household, decide):
    """Section 8: the full account is of a refusal: a grant or a question has no later policies
    (every policy was reached) and no "what would change it"."""
    for decision in (decide(household, "ann", "book"), decide(household, "ann", "kitchen knife")):
        assert decision.later == () and decision.changes is None
