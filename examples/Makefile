# The shot's assets and frames as Make targets (issue 13, with the ring standing in for
# the ship until the ship mesh exists). From the repository root, after `make build`:
#
#   make -C examples -j2                  # everything into out/shot
#   make -C examples -j2 OUT=/tmp/shot    # the same bytes in another folder
#
# Only stale outputs are rebuilt: touching the mesh rebuilds its parts, the shot,
# the frames and the sheet, never the terrain; touching the script rebuilds the shot
# and what follows. The frames are rendered in chunks, so -j renders several at once;
# chunks equal one run (render.md, "Jobs, chunks and determinism").

BUILD ?= $(CURDIR)/../build
OUT ?= $(CURDIR)/../out/shot
MESH ?= $(CURDIR)/data/ring.obj
SCRIPT ?= $(CURDIR)/shot/shot.txt
SEED ?= 7
SIZE ?= 640x360

FRACTURE := $(BUILD)/cli/fracture
SIMULATE := $(BUILD)/cli/simulate
RENDER := $(BUILD)/cli/render
MAKE_TERRAIN := $(BUILD)/examples/make_terrain
# Every third frame of the 3 s shot (0 to 87), in three chunks.
CHUNKS := 0-27:3 30-57:3 60-87:3
RENDER_FLAGS := --camera follow --size $(SIZE) --samples 4 --png -q

.PHONY: all frames clean chunk-count
all: $(OUT)/contact_sheet.png frames

$(OUT):
	mkdir -p $@

$(OUT)/terrain.glb: $(MAKE_TERRAIN) | $(OUT)
	$(MAKE_TERRAIN) -o $@ --seed $(SEED) --origin 0,-4,0 --boards 3 -q

$(OUT)/parts.glb: $(MESH) $(FRACTURE) | $(OUT)
	$(FRACTURE) $(MESH) --voronoi 24 --seed $(SEED) --density 2400 -o $@ -q

# The script sits beside its terrain: it names it relative to its own folder.
$(OUT)/shot.txt: $(SCRIPT) | $(OUT)
	cp $(SCRIPT) $@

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
	$(RENDER) $(OUT)/shot.glb -o '$(OUT)/sheet/%04d.exr' --frames 0-87:8 --camera follow --size 256x144 \
	  --contact-sheet $@ -q

clean:
	rm -rf $(OUT)
