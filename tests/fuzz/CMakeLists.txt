# replay of the fuzz corpus; owned by the BVH work
