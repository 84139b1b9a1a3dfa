<scene/>
