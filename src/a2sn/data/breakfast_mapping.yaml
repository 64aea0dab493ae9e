# Breakfast sub-action -> the object event our perception would produce (a2sn convert-breakfast).
# Only "<object> present" and "<object> moving": an object-event perception sees objects on the
# table and objects being handled, never the verb. Rules, in order:
# - take_X: X is brought to the table, so "X present", from the take until the recording ends
#   (the object then stays on the table, as the node's event extraction reports it);
# - otherwise the object in the person's hand is "moving" for the sub-action's duration: the
#   container poured from, the tool stirred with, the food cut, cracked or peeled;
# - objects are physical things (the poured liquid is its container: the kettle, the squeezer);
# - SIL ("nothing happening") is no event and is dropped by the converter, not listed here.
take_bowl: bowl present
take_cup: cup present
take_plate: plate present
take_eggs: egg present
take_knife: knife present
take_glass: glass present
take_squeezer: squeezer present
take_topping: topping present
take_butter: butter present
pour_cereals: cereals moving        # the cereal box is poured from
pour_milk: milk moving              # the milk carton
pour_coffee: coffee moving          # the coffee pot
pour_sugar: sugar moving            # the sugar jar (poured or spooned: the same object handled)
spoon_sugar: sugar moving
spoon_powder: powder moving         # the cocoa powder tin
spoon_flour: flour moving           # the flour bag (poured or spooned)
pour_flour: flour moving
pour_oil: oil moving                # the oil bottle
pour_water: kettle moving           # hot water comes from the kettle
pour_juice: squeezer moving         # the juice is poured from the squeezer's jug
add_teabag: teabag moving
add_saltnpepper: saltnpepper moving # the salt and pepper shakers, one object for the annotation
butter_pan: butter moving           # butter put into the pan
smear_butter: butter moving
crack_egg: egg moving
stir_egg: spoon moving              # every stir_X: the stirring tool moves, X is only its target
stir_cereals: spoon moving
stir_coffee: spoon moving
stir_milk: spoon moving
stir_tea: spoon moving
stir_fruit: spoon moving
stir_dough: spoon moving
pour_dough2pan: bowl moving         # the dough is poured from its bowl
pour_egg2pan: bowl moving           # the beaten egg from its bowl
fry_egg: pan moving                 # frying: the pan (and what is in it) is handled
fry_pancake: pan moving
stirfry_egg: pan moving
put_egg2plate: pan moving           # food slid from the pan onto the plate
put_pancake2plate: pan moving
cut_orange: orange moving
squeeze_orange: orange moving
cut_fruit: fruit moving
peel_fruit: fruit moving
put_fruit2bowl: fruit moving
cut_bun: bun moving
put_bunTogether: bun moving
put_toppingOnTop: topping moving
