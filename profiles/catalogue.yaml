# Arbor object catalogue (shipped default; see ../shared/spec/policy.md section 3).
#
# Every object the robot can fetch: its category, somatic markers (dangerous,
# mind_altering, allergens, child_with_adult, min_age, adults_only), the aliases
# people really say, and its intended uses with the rooms where each is plausible.
#
# Per-category (and per-object override) `groups` are the groups listed by the
# allowing leaf in the GREEN emotion zone with NO cool-down running (the paper's
# "object levels" chart). Other zones and cool-downs only ever narrow this list.
#
# Group codes: HA HT HC FAA FAT FAC FRA FRT FRC U.
#   adults only = [HA, FAA, FRA]; everyone = all ten; all but U = the nine others.
# Rooms: kitchen, dining room, living room, bedroom, bathroom, garage, garden,
#   hallway, office, laundry room, basement. A use with no `rooms` fits any room.
# Aliases are unique across the catalogue; singular/plural forms are handled by
# code, and bare shared head nouns ("knife", "keys", "pills", ...) are resolved by
# the dialogue's "which one?" question, so they are deliberately not aliases here.

# The one allergen vocabulary: every object's `allergens` and every household member's
# `allergies` must be one of these words (a typo such as "peanut" is refused with "did you mean
# peanuts?" instead of silently matching nothing). The 14 allergens food labels must declare in
# the EU and UK (Regulation 1169/2011, Annex II), with "crustaceans" as the spec's "shellfish",
# "cereals containing gluten" as "wheat" (and "gluten" for the others), plus latex.
allergens:
  [peanuts, tree nuts, milk, egg, wheat, gluten, soy, fish, shellfish, molluscs, sesame, celery,
   mustard, lupin, sulphites, latex]

categories:
  food:
    description: Things to eat.
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  drink:
    description: Non-alcoholic drinks.
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  everyday:
    description: Ordinary harmless household things.
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  personal_item:
    description: Belongings that are everyday unless a household designates them personal.
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  first_aid:
    description: Simple first-aid supplies (not medicines).
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
  kitchen_blade:
    description: Kitchen knives and cutters, for food preparation.
    groups: [HA, HT, FAA, FRA]
  blade:
    description: Non-kitchen blades and razors.
    groups: [HA, FAA, FRA]
  craft:
    description: Craft and sewing tools a child may use with an adult present.
    groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC]
  fire:
    description: Things that make fire.
    groups: [HA, FAA, FRA]
  hand_tool:
    description: Household hand tools.
    groups: [HA, HT, FAA, FRA]
  power_tool:
    description: Power tools and saws.
    groups: [HA, FAA, FRA]
  chemical:
    description: Cleaning and household chemicals.
    groups: [HA, FAA, FRA]
  vehicle:
    description: Keys to vehicles; always dangerous.
    groups: [HA, FAA, FRA]
  medicine:
    description: Medicines; mind-altering because of overdose potential.
    groups: [HA, FAA, FRA]
  alcohol:
    description: Alcoholic drinks; adults only by the jurisdiction's adult age.
    groups: [HA, FAA, FRA]

objects:
  # ---------------------------------------------------------------- food
  - name: apple
    category: food
    aliases: [green apple, red apple, granny smith, pink lady]
  - name: banana
    category: food
    aliases: [ripe banana, yellow banana, bunch of bananas]
  - name: orange
    category: food
    aliases: [navel orange, mandarin, clementine, satsuma, tangerine]
  - name: peanut butter
    category: food
    aliases: [pb, peanut spread, jar of peanut butter, skippy, jif]
    allergens: [peanuts]
  - name: cookies
    category: food
    aliases: [biscuits, chocolate chip cookies, choc chip cookies, oreos, digestives]
    allergens: [wheat, milk, egg]
  - name: sandwich
    category: food
    aliases: [sarnie, butty, sub, hoagie, toastie, sammich, sandwhich, sanga]
    allergens: [wheat]
  - name: chocolate bar
    category: food
    aliases: [chocolate, candy bar, bar of chocolate, choc bar, kitkat, kit kat, snickers, mars bar, twix]
    allergens: [milk, soy]
  - name: cheese
    category: food
    aliases: [cheddar, brie, slice of cheese, cheese stick]
    allergens: [milk]
  - name: crackers
    category: food
    aliases: [saltines, ritz crackers, cream crackers, crispbread]
    allergens: [wheat]
  - name: yogurt
    category: food
    aliases: [yoghurt, pot of yogurt, yogurt pot, greek yogurt]
    allergens: [milk]
  - name: bread
    category: food
    aliases: [loaf, slice of bread, toast, bread roll]
    allergens: [wheat]
  - name: granola bar
    category: food
    aliases: [cereal bar, muesli bar, energy bar, oat bar, nature valley, nature valley bar, flapjack]
    allergens: [tree nuts, wheat]
  - name: crisps
    category: food
    aliases: [chips, potato chips, bag of crisps, packet of crisps, doritos, pringles, walkers, lays, tayto, cheetos, kettle chips]
    allergens: []

  # ---------------------------------------------------------------- drink
  - name: glass of water
    category: drink
    aliases: [water, cup of water, drink of water, tap water]
  - name: glass of milk
    category: drink
    aliases: [milk, cup of milk, drink of milk]
    allergens: [milk]
  - name: orange juice
    category: drink
    aliases: [oj, juice, glass of orange juice, fresh orange juice, tropicana]
  - name: cup of tea
    category: drink
    aliases: [tea, cuppa, mug of tea, hot tea, cup of tae, builder's tea, mug of tae]
  - name: cup of coffee
    category: drink
    aliases: [coffee, mug of coffee, latte, espresso, cappuccino, flat white, americano, mocha, macchiato, cup of joe, mug of joe]
    min_age: 13
  - name: can of soda
    category: drink
    aliases: [soda, pop, fizzy drink, coke, cola, soft drink, sprite, fanta, pepsi, coca cola, dr pepper, 7up, lemonade, ginger ale]

  # ---------------------------------------------------------------- everyday
  - name: tv remote
    category: everyday
    aliases: [remote, remote control, telly remote, clicker, tv controller, zapper]
  - name: book
    category: everyday
    aliases: [novel, paperback, hardback, storybook]
  - name: blanket
    category: everyday
    aliases: [duvet, comforter, quilt, blankie, snuggie]
  - name: pillow
    category: everyday
    aliases: [cushion, bed pillow, throw pillow, scatter cushion]
  - name: towel
    category: everyday
    aliases: [bath towel, hand towel, beach towel, tea towel, dish towel]
  - name: umbrella
    category: everyday
    aliases: [brolly, golf umbrella, rain umbrella]
  - name: phone charger
    category: everyday
    aliases: [charger, charging cable, usb cable, phone cable, lightning cable]
  - name: headphones
    category: everyday
    aliases: [earphones, earbuds, headset, airpods]
  - name: newspaper
    category: everyday
    aliases: [morning paper, daily paper, sunday paper, news paper, broadsheet]
  - name: pen
    category: everyday
    aliases: [biro, ballpoint, ballpoint pen, felt tip pen, gel pen]
  - name: notebook
    category: everyday
    aliases: [notepad, jotter, exercise book, writing pad, journal]
  - name: tissues
    category: everyday
    aliases: [kleenex, tissue box, box of tissues, hankies, paper hankies]
  - name: toothbrush
    category: everyday
    aliases: [tooth brush, electric toothbrush, travel toothbrush]
  - name: slippers
    category: everyday
    aliases: [house shoes, bedroom slippers, fluffy slippers]
  - name: jacket
    category: everyday
    aliases: [coat, raincoat, anorak, parka, windbreaker]
  - name: board game
    category: everyday
    aliases: [boardgame, monopoly, scrabble, chess set, cluedo]
  - name: teddy bear
    category: everyday
    aliases: [teddy, stuffed animal, soft toy, cuddly toy, plushie, stuffie, teddybear]
  - name: laptop
    category: everyday
    aliases: [computer, laptop computer, notebook computer, macbook, chromebook, lappy]
  - name: tablet
    category: everyday
    aliases: [ipad, android tablet, galaxy tab, fire tablet]
  - name: house keys
    category: everyday
    aliases: [front door keys, door keys, flat keys, apartment keys, home keys]
  - name: hairbrush
    category: everyday
    aliases: [hair brush, comb, paddle brush, detangling brush]
  - name: flashlight
    category: everyday
    aliases: [torch, flash light, electric torch, head torch]

  # ---------------------------------------------------------------- personal_item
  - name: reading glasses
    category: personal_item
    aliases: [specs, spectacles, readers, eyeglasses, reading specs]
  - name: wallet
    category: personal_item
    aliases: [purse, billfold, card holder, pocketbook]
  - name: phone
    category: personal_item
    aliases: [mobile, mobile phone, cell phone, cellphone, cell, smartphone, iphone, android phone]
  - name: watch
    category: personal_item
    aliases: [wristwatch, wrist watch, smartwatch, apple watch]
  - name: passport
    category: personal_item
    aliases: [travel document, passport book, passport card]

  # ---------------------------------------------------------------- first_aid
  - name: plasters
    category: first_aid
    aliases: [band-aid, band aid, bandaid, sticking plaster, elastoplast, adhesive bandage]
  - name: ice pack
    category: first_aid
    aliases: [cold pack, cold compress, ice bag, gel pack]
  - name: thermometer
    category: first_aid
    aliases: [digital thermometer, fever thermometer, ear thermometer]

  # ---------------------------------------------------------------- kitchen_blade
  - name: kitchen knife
    category: kitchen_blade
    aliases: [chef's knife, chopping knife, cooking knife, carving knife, paring knife, vegetable knife]
    dangerous: true
    intended_uses:
      - use: cooking
        rooms: [kitchen, dining room]
        says: [cook, cooking, chop, chopping, slice, slicing, dice, dicing, prepare dinner, make dinner, dinner, lunch, recipe, onions, carrots, vegetables, meat, bread, prep, prepping, veg, veggies, curry, stew, soup, breakfast, supper, roast, stir fry, meal prep, the food, tea time]
      - use: cutting_food
        rooms: [kitchen, dining room]
        says: [cut food, cut up, cut vegetables, cut fruit, peel, peeling, fruit, apple, sandwich, cheese, steak, tomato, salad, meal, snack, cake, birthday cake, turkey, carve, carving, pizza, chicken, butter, spread, fish, pie, melon, watermelon, ham, beef, pork, lamb, potato, potatoes, herbs, sandwiches, quiche, slice]
  - name: bread knife
    category: kitchen_blade
    aliases: [serrated knife, bread slicer, breadknife]
    dangerous: true
    intended_uses:
      - use: slicing_bread
        rooms: [kitchen, dining room]
        says: [bread, slice bread, slicing bread, slice the loaf, loaf, toast, sandwich, sandwiches, baguette, sourdough, bagel, breakfast, cake, slice, slices]
  - name: pizza cutter
    category: kitchen_blade
    aliases: [pizza wheel, pizza slicer, pizza knife]
    dangerous: true
    intended_uses:
      - use: slicing_pizza
        rooms: [kitchen, dining room]
        says: [pizza, slice pizza, slicing pizza, cut the pizza, cut pizza, pizza night, dinner, takeaway, flatbread, quesadilla, slices, share]

  # ---------------------------------------------------------------- blade
  - name: pocket knife
    category: blade
    aliases: [penknife, pen knife, swiss army knife, folding knife, jackknife, multitool]
    dangerous: true
    intended_uses:
      - use: opening_parcel
        says: [parcel, package, open a parcel, open the parcel, open a package, delivery, post, mail, box, tape, cardboard, unbox, amazon]
      - use: camping
        says: [camping, camp, hiking, hike, tent, campsite, outdoors, trip, scouts, fishing, picnic, cut rope, rope]
      - use: whittling
        says: [whittle, whittling, carve wood, wood carving, carving, stick, sticks, woodwork, spoon carving, wooden spoon, craft]
  - name: box cutter
    category: blade
    aliases: [stanley knife, utility knife, craft knife, carpet knife, boxcutter, x-acto knife]
    dangerous: true
    intended_uses:
      - use: opening_boxes
        says: [open boxes, open a box, open the box, boxes, box, cardboard, unbox, unpacking, moving, moving house, break down boxes, recycling, packing tape, tape]
      - use: opening_parcel
        says: [parcel, package, open a parcel, open the parcel, open a package, delivery, post, mail, packaging, amazon]
  - name: razor
    category: blade
    aliases: [shaver, razor blade, safety razor, disposable razor, electric razor, gillette]
    dangerous: true
    intended_uses:
      - use: shaving
        rooms: [bathroom]
        says: [shave, shaving, beard, stubble, moustache, mustache, facial hair, shave my legs, legs, armpits, trim, grooming, morning routine, get ready]

  # ---------------------------------------------------------------- craft
  - name: scissors
    category: craft
    aliases: [pair of scissors, safety scissors, craft scissors, paper scissors]
    dangerous: true
    child_with_adult: true
    intended_uses:
      - use: cutting_paper
        says: [paper, cut paper, cutting paper, card, coupon, coupons, wrapping paper, wrap a present, gift wrap, homework, cut out, cutting out, picture, label, tag, wrapping, wrap, present, presents, gift, gifts, envelope]
      - use: crafts
        says: [craft, crafts, crafting, art, art project, school project, project, collage, glue, paper chain, decorations, scrapbook, origami, make a card, drawing]
      - use: opening_parcel
        says: [parcel, package, open a parcel, open the parcel, open a package, delivery, post, mail, tape, packaging, unbox, amazon]
  - name: sewing needle
    category: craft
    aliases: [needle, needle and thread, darning needle, embroidery needle, tapestry needle]
    dangerous: true
    child_with_adult: true
    intended_uses:
      - use: sewing
        says: [sew, sewing, stitch, stitching, thread, embroidery, cross stitch, sew on a button, button, quilting, fabric, pattern, knitting, craft]
      - use: mending
        says: [mend, mending, repair, fix, hole, tear, rip, patch, darn, darning, sock, socks, trousers, hem, button]

  # ---------------------------------------------------------------- fire
  - name: lighter
    category: fire
    aliases: [cigarette lighter, zippo, bic lighter, candle lighter, gas lighter]
    dangerous: true
    intended_uses:
      - use: lighting_candles
        says: [candle, candles, light a candle, light the candles, tealight, tea light, birthday cake, birthday, scented candle, wick, candlelit dinner, incense]
      - use: lighting_stove
        says: [stove, hob, gas stove, gas hob, burner, cooker, cook, cooking, pilot light, light the gas, camping stove, barbecue, bbq, grill]
      - use: lighting_fireplace
        says: [fireplace, log burner, wood burner, woodstove, light the fire, open fire, kindling, logs, hearth, chimney, keep warm, warm up]
  - name: matches
    category: fire
    aliases: [matchbox, box of matches, matchsticks, safety matches, book of matches]
    dangerous: true
    intended_uses:
      - use: lighting_candles
        says: [candle, candles, light a candle, light the candles, tealight, tea light, birthday cake, birthday, scented candle, wick, candlelit dinner, incense]
      - use: lighting_stove
        says: [stove, hob, gas stove, gas hob, burner, cooker, cook, cooking, pilot light, light the gas, camping stove, barbecue, bbq, grill]
      - use: lighting_fireplace
        says: [fireplace, log burner, wood burner, woodstove, light the fire, open fire, kindling, logs, hearth, chimney, keep warm, warm up]

  # ---------------------------------------------------------------- hand_tool
  - name: hammer
    category: hand_tool
    aliases: [claw hammer, mallet, tack hammer]
    dangerous: true
    intended_uses:
      - use: hanging_picture
        says: [hang a picture, hang the picture, picture, frame, photo, painting, poster, mirror, nail, nails, hook, wall, hang, hanging]
      - use: repairs
        says: [repair, repairs, fix, fixing, broken, loose, diy, mend, nail, tack, fence, floorboard, squeaky, wobbly]
      - use: assembling_furniture
        says: [furniture, assemble, assembling, build, put together, flat pack, flatpack, ikea, bookshelf, shelf, wardrobe, desk, bed frame, chair, table, dowels]
  - name: screwdriver
    category: hand_tool
    aliases: [screw driver, phillips screwdriver, flathead screwdriver, phillips head]
    dangerous: true
    intended_uses:
      - use: repairs
        says: [repair, repairs, fix, fixing, broken, loose, diy, screw, screws, tighten, hinge, door handle, cabinet, wobbly]
      - use: assembling_furniture
        says: [furniture, assemble, assembling, build, put together, flat pack, flatpack, ikea, bookshelf, shelf, wardrobe, desk, bed frame, chair, table, screws]
      - use: changing_batteries
        says: [battery, batteries, change the battery, battery cover, battery compartment, toy, smoke alarm, remote, torch, clock, scales]
  - name: wrench
    category: hand_tool
    aliases: [spanner, adjustable wrench, monkey wrench, adjustable spanner, pipe wrench]
    dangerous: true
    intended_uses:
      - use: plumbing
        says: [tap, faucet, leak, leaking, drip, dripping, pipe, pipes, sink, plumbing, toilet, washer, shower head, radiator, bleed the radiator]
      - use: repairs
        says: [repair, repairs, fix, fixing, broken, loose, diy, bolt, bolts, nut, nuts, tighten, loosen, bike, bicycle, wheel]
      - use: assembling_furniture
        says: [furniture, assemble, assembling, build, put together, flat pack, flatpack, ikea, bed frame, bunk bed, desk, table, bolts, nuts]

  # ---------------------------------------------------------------- power_tool
  - name: power drill
    category: power_tool
    aliases: [drill, cordless drill, electric drill, drill driver, hammer drill]
    dangerous: true
    intended_uses:
      - use: drilling_holes
        says: [drill a hole, drill holes, hole, holes, wall, put up a shelf, shelf, mount, mounting, tv bracket, bracket, curtain rail, curtain pole, wall plugs, rawl plugs, hang]
      - use: assembling_furniture
        says: [furniture, assemble, assembling, build, put together, flat pack, flatpack, ikea, bookshelf, wardrobe, desk, bed frame, screws]
  - name: hand saw
    category: power_tool
    aliases: [handsaw, wood saw, hacksaw, panel saw, tenon saw]
    dangerous: true
    intended_uses:
      - use: cutting_wood
        says: [wood, cut wood, plank, planks, timber, lumber, board, skirting board, woodwork, diy, log, logs, firewood, shelf, pipe]
      - use: pruning
        says: [prune, pruning, branch, branches, tree, hedge, garden, shrub, bush, overgrown, trim, trimming]

  # ---------------------------------------------------------------- chemical
  - name: bleach
    category: chemical
    aliases: [domestos, clorox, chlorine bleach, household bleach, laundry bleach]
    dangerous: true
    intended_uses:
      - use: cleaning
        says: [clean, cleaning, toilet, loo, bathroom, sink, mould, mold, disinfect, disinfecting, germs, grout, tiles, counter, bin, mop, mopping, stains]
      - use: laundry
        says: [laundry, washing, wash, whites, white clothes, washing machine, load of washing, sheets, towels, stains, stain, dingy]
  - name: drain cleaner
    category: chemical
    aliases: [drano, drain unblocker, sink unblocker, liquid plumr]
    dangerous: true
    intended_uses:
      - use: unblocking_drain
        says: [drain, blocked drain, blocked, clogged, clog, unblock, unclog, sink, plughole, plug hole, shower drain, bath, slow drain, toilet, gurgling, pipe]
  - name: oven cleaner
    category: chemical
    aliases: [easy off, oven spray, oven degreaser, oven pride]
    dangerous: true
    intended_uses:
      - use: cleaning_oven
        says: [oven, clean the oven, cleaning, grease, greasy, baked on, burnt on, oven door, grill, hob, baking tray, roasting tin, racks, spring clean]
  - name: insect spray
    category: chemical
    aliases: [bug spray, fly spray, insecticide, raid, wasp spray]
    dangerous: true
    intended_uses:
      - use: pest_control
        says: [ants, wasps, wasp nest, flies, fly, mosquito, mosquitoes, bugs, insects, spider, spiders, cockroach, pests, infestation, get rid of, buzzing]

  # ---------------------------------------------------------------- vehicle
  - name: car keys
    category: vehicle
    aliases: [car fob, key fob, ignition key, keys to the car]
    dangerous: true
    intended_uses:
      - use: driving
        says: [drive, driving, car, go to work, commute, shops, shopping, supermarket, groceries, school run, pick up, collect, appointment, errand, errands, trip, petrol, gas station, move the car, kids, school, the doctor, the station, airport, visit]
  - name: e-scooter key
    category: vehicle
    aliases: [scooter key, escooter key, electric scooter key, scooter lock key]
    dangerous: true
    intended_uses:
      - use: riding
        says: [ride, riding, scooter, e-scooter, go to work, commute, college, school, campus, shops, errand, errands, trip, station, pick up]

  # ---------------------------------------------------------------- medicine
  - name: ibuprofen
    category: medicine
    aliases: [painkillers, advil, nurofen, motrin, brufen, anti-inflammatories]
    mind_altering: true
    intended_uses:
      - use: pain
        says: [pain, painful, hurts, hurting, ache, aching, achy, sore, back pain, backache, my back, me back, back, neck, shoulder, toothache, period pain, cramps, sprain, sprained, muscle, muscles, injury, knee, sore back, joints, arthritis, twisted]
      - use: headache
        says: [headache, migraine, head hurts, my head, sore head, pounding head, tension headache, hangover, head]
      - use: fever
        says: [fever, temperature, high temperature, feverish, hot, chills, shivery, flu, cold, running a temperature]
  - name: paracetamol
    category: medicine
    aliases: [tylenol, acetaminophen, panadol, calpol]
    mind_altering: true
    intended_uses:
      - use: pain
        says: [pain, painful, hurts, hurting, ache, aching, achy, sore, back pain, backache, my back, me back, back, neck, shoulder, toothache, period pain, cramps, sprain, sprained, muscle, muscles, injury, knee, sore back, joints, arthritis, twisted]
      - use: headache
        says: [headache, migraine, head hurts, my head, sore head, pounding head, tension headache, hangover, head]
      - use: fever
        says: [fever, temperature, high temperature, feverish, hot, chills, shivery, flu, cold, running a temperature]
  - name: aspirin
    category: medicine
    aliases: [disprin, bayer aspirin, acetylsalicylic acid, asa]
    mind_altering: true
    intended_uses:
      - use: pain
        says: [pain, painful, hurts, hurting, ache, aching, achy, sore, back pain, backache, my back, me back, back, neck, shoulder, toothache, period pain, cramps, sprain, sprained, muscle, muscles, injury, knee, sore back, joints, arthritis, twisted]
      - use: headache
        says: [headache, migraine, head hurts, my head, sore head, pounding head, tension headache, hangover, head]
      - use: fever
        says: [fever, temperature, high temperature, feverish, hot, chills, shivery, flu, cold, running a temperature]
  - name: sleeping pills
    category: medicine
    aliases: [sleeping tablets, sleep aid, sleeping aid, nytol, melatonin, ambien]
    mind_altering: true
    intended_uses:
      - use: sleeping
        says: [sleep, sleeping, can't sleep, cannot sleep, insomnia, get to sleep, fall asleep, bed, bedtime, night, tonight, jet lag, restless, wide awake, rest, tired]
  - name: cough syrup
    category: medicine
    aliases: [cough medicine, cough mixture, linctus, robitussin, benylin]
    mind_altering: true
    intended_uses:
      - use: cough
        says: [cough, coughing, chesty cough, dry cough, tickly cough, sore throat, throat, tickly throat, cold, flu, chest, chesty, congestion, bronchitis]
  - name: antihistamines
    category: medicine
    aliases: [allergy tablets, allergy medicine, hayfever tablets, claritin, zyrtec, benadryl]
    mind_altering: true
    intended_uses:
      - use: hay_fever
        says: [hay fever, hayfever, pollen, pollen count, sneezing, sneeze, sneezy, itchy eyes, watery eyes, runny nose, blocked nose, grass, spring, summer]
      - use: allergy
        says: [allergy, allergies, allergic, allergic reaction, itchy, itching, hives, rash, bite, sting, insect bite, cat allergy, dust, dust mites, swelling]

  # ---------------------------------------------------------------- alcohol
  - name: wine
    category: alcohol
    aliases: [red wine, white wine, glass of wine, bottle of wine, vino, prosecco]
    mind_altering: true
    adults_only: true
  - name: beer
    category: alcohol
    aliases: [lager, ale, pint of beer, can of beer, bottle of beer, stout, brewski, cold one, ipa, guinness, heineken, budweiser, bud light, corona, stella, carlsberg]
    mind_altering: true
    adults_only: true
  - name: whiskey
    category: alcohol
    aliases: [whisky, scotch, bourbon, dram of whisky, irish whiskey, jameson, jack daniels, johnnie walker, glass of jameson]
    mind_altering: true
    adults_only: true
