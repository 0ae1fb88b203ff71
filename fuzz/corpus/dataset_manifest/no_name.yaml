description: nothing
