# The seed's shot (issue 13) as Make targets: ships from a level file, broken into glued
# Voronoi pieces, fly over fault-line terrain, are hit, and burst into pieces that
# trail smoke and land. From the repository root, after `make build`:
#
#   make -C examples -j2                  # everything into out/shot
#   make -C examples -j2 OUT=/tmp/shot    # the same bytes in another folder
#
# Only stale outputs are rebuilt: touching the level file rebuilds the fleet, its
# parts, the shot, the frames and the sheet, never the terrain; touching a tool
# rebuilds what it makes and what follows. The frames are rendered in chunks, so -j
# renders several at once; chunks equal one run (render.md, "Jobs, chunks and
# determinism").

BUILD ?= $(CURDIR)/../build
OUT ?= $(CURDIR)/../out/shot
LEVELS ?= $(CURDIR)/shot/levels.txt
SEED ?= 7
SIZE ?= 640x360

FRACTURE := $(BUILD)/cli/fracture
SIMULATE := $(BUILD)/cli/simulate
RENDER := $(BUILD)/cli/render
MAKE_TERRAIN := $(BUILD)/examples/make_terrain
LEVEL_TO_SHOT := $(BUILD)/examples/level_to_shot
# Every third frame of the 5 s shot (0 to 147), in three chunks.
CHUNKS := 0-48:3 51-99:3 102-147:3
RENDER_FLAGS := --camera game --size $(SIZE) --samples 4 --png -q

.PHONY: all frames clean chunk-count
all: $(OUT)/contact_sheet.png frames

$(OUT):
	mkdir -p $@

$(OUT)/terrain.glb: $(MAKE_TERRAIN) | $(OUT)
	$(MAKE_TERRAIN) -o $@ --seed $(SEED) --origin 0,-4,0 --boards 3 -q

# The fleet, its Voronoi seeds and the script, from the level file in one run, which
# writes fleet.glb first. (Not a grouped target: make 4.3's -n stops at one.)
$(OUT)/fleet.glb: $(LEVELS) $(LEVEL_TO_SHOT) | $(OUT)
	$(LEVEL_TO_SHOT) $(LEVELS) -o $(OUT) --seed $(SEED) -q
$(OUT)/seeds.txt $(OUT)/shot.txt: $(OUT)/fleet.glb ;

$(OUT)/parts.glb: $(OUT)/fleet.glb $(OUT)/seeds.txt $(FRACTURE)
	$(FRACTURE) $(OUT)/fleet.glb --points $(OUT)/seeds.txt --density 500 -o $@ -q

$(OUT)/shot.glb: $(OUT)/parts.glb $(OUT)/shot.txt $(OUT)/terrain.glb $(SIMULATE)
	$(SIMULATE) $(OUT)/parts.glb $(OUT)/shot.txt -o $@ --track $(OUT)/shot_track.csv -q

# One stamp a chunk: the frames of a range, written by one render.
STAMPS := $(foreach c,$(CHUNKS),$(OUT)/frames/.chunk_$(subst :,_,$(c)))
frames: $(STAMPS)
$(OUT)/frames/.chunk_%: $(OUT)/shot.glb $(RENDER)
	mkdir -p $(OUT)/frames
	$(RENDER) $(OUT)/shot.glb -o '$(OUT)/frames/%04d.exr' --frames $(subst _,:,$*) $(RENDER_FLAGS)
	touch $@

# For job arrays (examples/slurm/shot.sh): how many chunks, and chunk N (from 0) alone.
chunk-count:
	@echo $(words $(CHUNKS))
.SECONDEXPANSION:
chunk-%: $$(word $$(shell expr $$* + 1),$$(STAMPS)) ;

$(OUT)/contact_sheet.png: $(OUT)/shot.glb $(RENDER)
	mkdir -p $(OUT)/sheet
	$(RENDER) $(OUT)/shot.glb -o '$(OUT)/sheet/%04d.exr' --frames 0-149:10 --camera game --size 256x144 \
	  --contact-sheet $@ -q

clean:
	rm -rf $(OUT)
